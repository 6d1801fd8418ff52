# FeatureLines examples: an outside project that uses the INSTALLED package.
#
#   cmake -S Examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-examples
#
# Tested by Testing/Install (CTest test Install.Package): install into a
# temporary prefix, configure, build and run against it.
cmake_minimum_required(VERSION 3.16)
# C++ only: the package must not need the C language of its consumers.
project(FeatureLinesExamples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(FeatureLines REQUIRED)
message(STATUS "FeatureLines ${FeatureLines_VERSION} from ${FeatureLines_DIR}")
message(STATUS "FeatureLines plugin: ${FeatureLines_PLUGIN}")

add_subdirectory(Pipeline)
