# SKATE_SANITIZE: the whole tree with AddressSanitizer (+ LeakSanitizer) and UBSan. Every
# finding aborts (no recovery), so a test that trips one fails even when run by hand.
# SKATE_FUZZ: libFuzzer targets (tests/fuzz, clang only). Everything is compiled with
# -fsanitize=fuzzer-no-link so the fuzzers see coverage of the project code they drive;
# only the fuzzer executables link libFuzzer's main.
if(SKATE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SKATE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKATE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT SKATE_SANITIZE)
    message(FATAL_ERROR "SKATE_FUZZ needs SKATE_SANITIZE=ON (a fuzzer without ASan/UBSan "
                        "misses most memory errors)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
