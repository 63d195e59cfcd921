find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder of tests, which mirror src/radiant/:
# tests/import/pbrt/*.cpp -> test_import_pbrt. data/, fuzz/ and support/ hold no tests.
file(GLOB_RECURSE RADIANT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(RADIANT_TEST_DIRS "")
foreach(source ${RADIANT_TEST_SOURCES})
  get_filename_component(dir ${source} DIRECTORY)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  if(NOT rel MATCHES "^(data|fuzz|support)(/|$)")
    list(APPEND RADIANT_TEST_DIRS ${rel})
  endif()
endforeach()
list(REMOVE_DUPLICATES RADIANT_TEST_DIRS)
list(SORT RADIANT_TEST_DIRS)

foreach(rel ${RADIANT_TEST_DIRS})
  string(REPLACE "/" "_" name ${rel})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${rel}/*.cpp)
  add_executable(test_${name} ${sources})
  target_compile_options(test_${name} PRIVATE ${RADIANT_WARNINGS})
  target_link_libraries(test_${name} PRIVATE radiant_core GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "support/..." helpers
  target_compile_definitions(test_${name} PRIVATE
    RADIANT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RADIANT_THIRD_PARTY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/third_party"
    RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RADIANT_BINARY="$<TARGET_FILE:radiant>")
  add_dependencies(test_${name} radiant)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
endforeach()
# The image tests write TIFF files of their own to read back.
target_link_libraries(test_image PRIVATE TIFF::TIFF)
