# libFuzzer targets for the scene parsers (tests/fuzz; docs/fuzzing.md). Included last by the
# top-level CMakeLists.txt when RADIANT_FUZZ is ON: radiant_core is then instrumented for
# coverage and built with AddressSanitizer and UndefinedBehaviorSanitizer, so a bug the fuzzer
# reaches inside our code stops it with a report instead of passing silently.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RADIANT_FUZZ needs clang (libFuzzer); configure with CC=clang CXX=clang++")
endif()

# UBSan aborts on its first finding, as ASan does: a report that scrolls past is no finding.
set(RADIANT_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
target_compile_options(radiant_core PRIVATE -fsanitize=fuzzer-no-link ${RADIANT_SANITIZERS}
                                            -fno-omit-frame-pointer -g)
# Whatever links the instrumented library needs the sanitizer runtimes.
target_link_options(radiant_core INTERFACE ${RADIANT_SANITIZERS})
target_compile_options(radiant PRIVATE ${RADIANT_SANITIZERS})

add_subdirectory(tests/fuzz)
