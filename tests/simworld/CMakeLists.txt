# Unit tests of simworld's libraries.
add_subdirectory(core)
add_subdirectory(lockstep)
