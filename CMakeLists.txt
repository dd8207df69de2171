cmake_minimum_required(VERSION 3.25)
project(furgather VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FURGATHER_SANITIZE "Build the host code with ASan and UBSan" OFF)
option(FURGATHER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FURGATHER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see tools/fuzz)" OFF)

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
# Only for the interactive viewer (furgather view); the batch renderer builds without it.
find_package(glfw3 3.3 QUIET)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Warnings are errors in every build type; the flags live on one interface target so that
# third-party headers (included as SYSTEM) stay out of it. -Wno-missing-field-initializers: the
# Vulkan idiom `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};` value-initializes the rest on purpose.
# -Wno-restrict: GCC 12 at -O3 reports impossible overlaps inside libstdc++'s std::string
# (GCC bug 105329), a false positive that would break release builds only.
add_library(furgather_warnings INTERFACE)
target_compile_options(furgather_warnings INTERFACE
    -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
    -Wno-missing-field-initializers -Wno-restrict -Werror)
if(FURGATHER_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/compile_shaders.cmake)

add_subdirectory(shaders)
add_subdirectory(host)
if(FURGATHER_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(FURGATHER_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
