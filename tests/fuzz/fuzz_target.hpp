#pragma once
// The entry point every fuzz target defines: libFuzzer's own (linked with -fsanitize=fuzzer in
// the fuzz build), or replay_main.cpp's caller in the normal build.

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
