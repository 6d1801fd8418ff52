find_package(GTest REQUIRED)
add_subdirectory(Cxx)
add_subdirectory(Python)
