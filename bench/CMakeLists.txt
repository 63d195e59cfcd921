# One benchmark program per bench/*.cpp.
file(GLOB RADIANT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${RADIANT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${RADIANT_WARNINGS})
  target_link_libraries(${name} PRIVATE radiant_core benchmark::benchmark)
endforeach()

# trace_bench measures Embree's raw rate beside Radiant's (the ceiling), and finds the bunny in
# tests/data/third_party (copied there with its SOURCE.md).
if(TARGET trace_bench)
  target_link_libraries(trace_bench PRIVATE embree)
  target_compile_definitions(trace_bench PRIVATE RADIANT_THIRD_PARTY_DATA="${PROJECT_SOURCE_DIR}/tests/data/third_party")
endif()

# mesh_bench sets assimp's smooth normals beside Radiant's crease normals.
if(TARGET mesh_bench)
  target_link_libraries(mesh_bench PRIVATE assimp::assimp)
endif()

# The llvmpipe peer of raster_bench's sphere (bench/peers/osmesa_sphere.cpp), built where
# Mesa's off-screen library is installed (Debian libosmesa6-dev); not linked to Radiant.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    add_executable(osmesa_sphere ${CMAKE_CURRENT_SOURCE_DIR}/peers/osmesa_sphere.cpp)
    target_link_libraries(osmesa_sphere PRIVATE PkgConfig::OSMESA)
  endif()
endif()
