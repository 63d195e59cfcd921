# One benchmark program per bench/*.cpp.
file(GLOB RADIANT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${RADIANT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${RADIANT_WARNINGS})
  target_link_libraries(${name} PRIVATE radiant_core benchmark::benchmark)
endforeach()
