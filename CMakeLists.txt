cmake_minimum_required(VERSION 3.20)
project(granlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANLAB_OPENMP "Parallelise the DEM kernels with OpenMP" ON)
option(GRANLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRANLAB_BUILD_BENCH "Build the Google Benchmark programs" ON)

if(GRANLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen assumes glibc's malloc is 16-byte aligned except under ASan, so template code
  # instantiated in differently configured units can free with the other convention; fix
  # the convention for every unit of a sanitizer build.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=0)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(GRANLAB_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# The version string recorded in law files and HDF5 outputs.
add_compile_definitions(GRANLAB_VERSION="${PROJECT_VERSION}"
                        GRANLAB_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

add_subdirectory(dem)
add_subdirectory(analysis)
add_subdirectory(plot)
add_subdirectory(calibrate)
add_subdirectory(continuum)
add_subdirectory(apps)

if(GRANLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
