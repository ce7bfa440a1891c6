# The fuzz build's flags (MIMESH_FUZZ, Testing/Fuzz/README.md): every target compiled after
# this is instrumented for AddressSanitizer, UndefinedBehaviorSanitizer (any finding aborts,
# so that libFuzzer keeps it) and libFuzzer's coverage; the targets in Testing/Fuzz add
# libFuzzer's main (-fsanitize=fuzzer). VTK's own libraries are Debian's, not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MIMESH_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++-14 "
    "-DCMAKE_C_COMPILER=clang-14; Debian's clang-14 and libclang-rt-14-dev)")
endif()
set(MIMESH_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_compile_options(${MIMESH_SANITIZE} -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
add_link_options(${MIMESH_SANITIZE})
