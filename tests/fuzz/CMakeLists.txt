# One libFuzzer program per scene parser: tests/fuzz/<name>_fuzzer.cpp -> <name>_fuzzer.
# Built only with -DRADIANT_FUZZ=ON (cmake/fuzz.cmake), never in CI; `make fuzz` builds them.
file(GLOB RADIANT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp)
set(RADIANT_FUZZERS "")
foreach(source ${RADIANT_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${RADIANT_WARNINGS} -fsanitize=fuzzer ${RADIANT_SANITIZERS} -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${RADIANT_SANITIZERS})
  target_link_libraries(${name} PRIVATE radiant_core)
  list(APPEND RADIANT_FUZZERS ${name})
endforeach()
add_custom_target(fuzzers DEPENDS ${RADIANT_FUZZERS})
