cmake_minimum_required(VERSION 3.25)
project(radiant VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RADIANT_NATIVE "Optimise for this machine's CPU (-march=native); binaries may not run elsewhere" OFF)
option(RADIANT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RADIANT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RADIANT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see docs/fuzzing.md)" OFF)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(pugixml REQUIRED)      # Mitsuba 3 XML scenes
find_package(ZLIB REQUIRED)         # CRC-32 checksums of checkpoints and solutions
find_package(TIFF REQUIRED)         # TIFF textures (libtiff)
# OpenSubdiv (Catmull-Clark and Loop subdivision): Debian 12's OpenSubdivConfig.cmake names
# static libraries the package does not ship, so find_package() fails; find the library directly.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(opensubdiv_cpu UNKNOWN IMPORTED)
set_target_properties(opensubdiv_cpu PROPERTIES
  IMPORTED_LOCATION "${OPENSUBDIV_CPU_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OPENSUBDIV_INCLUDE_DIR}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Our own code builds without warnings; third-party headers are included as SYSTEM.
set(RADIANT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

file(GLOB_RECURSE RADIANT_SOURCES CONFIGURE_DEPENDS src/radiant/*.cpp)
include(cmake/embed_builtin_scenes.cmake)
add_library(radiant_core STATIC ${RADIANT_SOURCES} ${RADIANT_BUILTIN_SCENE_SOURCE})
target_include_directories(radiant_core PUBLIC src)
target_compile_options(radiant_core PRIVATE ${RADIANT_WARNINGS})
target_link_libraries(radiant_core
  PUBLIC TBB::tbb
  PRIVATE embree assimp::assimp nlohmann_json::nlohmann_json OpenEXR::OpenEXR PkgConfig::STB
          pugixml::pugixml opensubdiv_cpu ZLIB::ZLIB TIFF::TIFF)
target_compile_definitions(radiant_core PUBLIC RADIANT_VERSION="${PROJECT_VERSION}")
if(RADIANT_NATIVE)
  target_compile_options(radiant_core PUBLIC -march=native)
endif()

file(GLOB RADIANT_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(radiant ${RADIANT_APP_SOURCES})
target_compile_options(radiant PRIVATE ${RADIANT_WARNINGS})
target_link_libraries(radiant PRIVATE radiant_core CLI11::CLI11)
target_include_directories(radiant PRIVATE app)

# `radiant view`: a window (GLFW), OpenGL to show the image, Dear ImGui for the controls
# (Debian's libimgui-dev carries the GLFW and OpenGL backends). Without them the command says
# how to get them.
option(RADIANT_VIEWER "Build the viewer into `radiant view` when GLFW, OpenGL and Dear ImGui are found" ON)
if(RADIANT_VIEWER)
  find_package(glfw3 CONFIG QUIET)
  find_package(OpenGL QUIET)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  if(glfw3_FOUND AND OPENGL_FOUND AND IMGUI_FOUND)
    file(GLOB RADIANT_VIEWER_SOURCES CONFIGURE_DEPENDS app/viewer/*.cpp)
    target_sources(radiant PRIVATE ${RADIANT_VIEWER_SOURCES})
    target_link_libraries(radiant PRIVATE glfw OpenGL::GL PkgConfig::IMGUI)
    target_compile_definitions(radiant PRIVATE RADIANT_HAVE_VIEWER)
  else()
    message(STATUS "radiant view: not built (GLFW ${glfw3_FOUND}, OpenGL ${OPENGL_FOUND}, Dear ImGui ${IMGUI_FOUND})")
  endif()
endif()

if(RADIANT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RADIANT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(RADIANT_FUZZ)
  include(cmake/fuzz.cmake)
endif()
