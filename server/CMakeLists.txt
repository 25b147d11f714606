add_subdirectory(platform)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(api)
