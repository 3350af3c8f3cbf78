# Process boundaries checked at configure time: no process links another
# process's core for a type they share (shared types live in common/). A
# process that links a forbidden library, directly or through any library it
# links, stops the configure with the chain that pulled it in.

# _swarm_link_closure(<root> <out-var>): every target (or plain library name)
# the root links, transitively, each as "name<TAB>chain" where chain is the
# path from the root. Walks LINK_LIBRARIES (what the target itself links) and
# INTERFACE_LINK_LIBRARIES (what it passes on); static libraries hand their
# PRIVATE dependencies on as $<LINK_ONLY:...>, which counts as linked.
function(_swarm_link_closure root out_var)
  set(seen "${root}")
  set(result "")
  set(queue "${root}")
  set(chain_${root} "${root}")
  while(queue)
    list(POP_FRONT queue current)
    set(deps "")
    if(TARGET ${current})
      get_target_property(imported ${current} IMPORTED)
      if(NOT imported)
        get_target_property(own ${current} LINK_LIBRARIES)
        if(own)
          list(APPEND deps ${own})
        endif()
      endif()
      get_target_property(passed ${current} INTERFACE_LINK_LIBRARIES)
      if(passed)
        list(APPEND deps ${passed})
      endif()
    endif()
    foreach(dep IN LISTS deps)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      # Other generator expressions (build/install interfaces, compiler
      # conditions) never name one of this project's libraries; "::@(...)"
      # entries only mark the directory a target_link_libraries call came from.
      if(dep MATCHES "^\\$<" OR dep MATCHES "^::@" OR dep STREQUAL "")
        continue()
      endif()
      if(NOT dep IN_LIST seen)
        list(APPEND seen "${dep}")
        list(APPEND queue "${dep}")
        set(chain_${dep} "${chain_${current}} -> ${dep}")
        list(APPEND result "${dep}\t${chain_${dep}}")
      endif()
    endforeach()
  endwhile()
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# swarm_forbid_links(TARGET <process> FORBID <regex>... [WHY <text>])
# Fails the configure if <process> links, transitively, a target whose name
# matches one of the regular expressions.
function(swarm_forbid_links)
  cmake_parse_arguments(L "" "TARGET;WHY" "FORBID" ${ARGN})
  if(NOT TARGET ${L_TARGET})
    message(FATAL_ERROR "swarm_forbid_links: no target ${L_TARGET}")
  endif()
  _swarm_link_closure(${L_TARGET} closure)
  foreach(entry IN LISTS closure)
    string(REPLACE "\t" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 chain)
    foreach(pattern IN LISTS L_FORBID)
      if(name MATCHES "${pattern}")
        message(FATAL_ERROR
          "${L_TARGET} links ${name} (${chain}), which matches the forbidden '${pattern}'. "
          "${L_WHY}")
      endif()
    endforeach()
  endforeach()
endfunction()
