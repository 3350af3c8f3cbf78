# Sanitizer build, chosen with one option for the whole tree:
#   -DSWARM_SANITIZE=address,undefined   ASan + UBSan (memory errors, UB)
#   -DSWARM_SANITIZE=thread              TSan (DDS listener and membership threads)
# Every object and link step gets the flags, so the libraries, the processes
# the integration tests start and the tests themselves are all instrumented.
# UBSan findings stop the program (-fno-sanitize-recover) so a test fails
# instead of printing a warning nobody reads.
set(SWARM_SANITIZE "" CACHE STRING
    "Sanitizers for every target: empty, address, undefined, address,undefined or thread")

if(SWARM_SANITIZE)
  string(REPLACE "," ";" _swarm_sanitizers "${SWARM_SANITIZE}")
  foreach(_s IN LISTS _swarm_sanitizers)
    if(NOT _s MATCHES "^(address|undefined|thread)$")
      message(FATAL_ERROR "SWARM_SANITIZE: unknown sanitizer '${_s}' "
                          "(valid: address, undefined, thread; comma-separated)")
    endif()
  endforeach()
  if("thread" IN_LIST _swarm_sanitizers AND "address" IN_LIST _swarm_sanitizers)
    message(FATAL_ERROR "SWARM_SANITIZE: thread and address cannot be combined")
  endif()
  set(_swarm_sanitize_flags -fsanitize=${SWARM_SANITIZE} -fno-omit-frame-pointer)
  if("undefined" IN_LIST _swarm_sanitizers)
    list(APPEND _swarm_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${_swarm_sanitize_flags})
  add_link_options(-fsanitize=${SWARM_SANITIZE})
  message(STATUS "Sanitizers: ${SWARM_SANITIZE}")
endif()
