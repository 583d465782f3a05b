# Developer tools.
add_executable(fetalprint-phantom phantom_main.cpp)
target_link_libraries(fetalprint-phantom PRIVATE fetalprint_phantom fetalprint_core fetalprint_warnings)
