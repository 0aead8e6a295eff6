cmake_minimum_required(VERSION 3.25)
project(hscell VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HSCELL_NATIVE "Optimise for this CPU (-march=native)" ON)
option(HSCELL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HSCELL_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see fuzz/README.md)" OFF)
add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict on std::string's operator+(const char*, std::string&&) at -O3: a
# false positive in libstdc++ (GCC bug 105329), not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(HSCELL_NATIVE)
  add_compile_options(-march=native)
endif()
# No fused multiply-adds behind our back: a*b + c contracted in one place and not in another
# makes two formulations of the same law differ in the last bit, and the results depend on the
# CPU. With contraction off the arithmetic is that of the source (and of LAMMPS).
add_compile_options(-ffp-contract=off)
# sqrt is correctly rounded either way; without errno it is one instruction and the contact
# loops vectorise (nothing here reads errno).
add_compile_options(-fno-math-errno)
if(HSCELL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(MPI COMPONENTS CXX)

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(fitting)
add_subdirectory(continuum)
add_subdirectory(campaign)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
if(HSCELL_FUZZ)
  add_subdirectory(fuzz)
endif()
