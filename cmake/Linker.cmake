# The linker. GNU gold (part of binutils, so already on every machine that
# builds this tree) links the large debug-info test executables in about
# half the time of the default ld.bfd, and the tree links about a hundred of
# them. -DSWARM_LINKER=default keeps the compiler's own choice.
set(SWARM_LINKER "gold" CACHE STRING "Linker for every target: gold or default")
set_property(CACHE SWARM_LINKER PROPERTY STRINGS gold default)
if(SWARM_LINKER STREQUAL "gold")
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=gold" SWARM_HAS_GOLD)
  if(NOT SWARM_HAS_GOLD)
    message(FATAL_ERROR "SWARM_LINKER=gold but the compiler cannot link with -fuse-ld=gold "
                        "(install binutils, or configure with -DSWARM_LINKER=default)")
  endif()
  add_link_options(-fuse-ld=gold)
elseif(NOT SWARM_LINKER STREQUAL "default")
  message(FATAL_ERROR "SWARM_LINKER: unknown value '${SWARM_LINKER}' (valid: gold, default)")
endif()
