# The shared libraries, one folder per concern. Order follows dependencies.
add_subdirectory(core)
add_subdirectory(transport)
add_subdirectory(symbolic)
add_subdirectory(symbolic_rpc)
add_subdirectory(geometry)
add_subdirectory(roadmap)
add_subdirectory(plan)
add_subdirectory(hybrid)
