find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per src/ folder: tests/<folder>/*.cpp -> test_<folder>.
file(GLOB RADIANT_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${RADIANT_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND NOT ${dir} MATCHES "/(data|fuzz|support)$")
    get_filename_component(name ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${name} ${sources})
      target_compile_options(test_${name} PRIVATE ${RADIANT_WARNINGS})
      target_link_libraries(test_${name} PRIVATE radiant_core GTest::gtest_main)
      target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # "support/..." helpers
      target_compile_definitions(test_${name} PRIVATE
        RADIANT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
        RADIANT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
        RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        RADIANT_BINARY="$<TARGET_FILE:radiant>")
      add_dependencies(test_${name} radiant)
      gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
