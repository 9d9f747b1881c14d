#pragma once
// The fuzz targets' bodies: one input through one reader (and, for models, the model build).
// A body returns normally when the input is read or rejected with musco::InputError; any other
// exception, a crash or a sanitizer report is a bug. libFuzzer drives them from tools/fuzz/
// (tools/fuzz.sh), and the normal suite replays every input that once failed
// (tests/fuzz/regressions/<target>/, fuzz_regressions_test.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

namespace musco::fuzz {

/// parseTable (.sto/.mot text).
void fuzzTable(const uint8_t* data, size_t size);
/// readExternalLoads on the input as the .xml, beside a fixed GRF table `grf.mot`, then
/// validateBodies against the tiny model's bodies.
void fuzzExternalLoads(const uint8_t* data, size_t size);
/// readOsimString, then the Simbody model, the muscle paths and their geometry at the default
/// pose.
void fuzzOsimModel(const uint8_t* data, size_t size);
/// readForceSetActuators on the input against the tiny model.
void fuzzForceSet(const uint8_t* data, size_t size);
/// expandSetupFile on the input as a .toml setup file, then the command line's NaN check, then
/// expandSetupFile again with a command's keys (the unknown-key check and its suggestion).
void fuzzSetupFile(const uint8_t* data, size_t size);

/// The body for a target name ("table", "external_loads", "osim_model", "force_set",
/// "setup_file"), or nullptr.
using FuzzBody = void (*)(const uint8_t*, size_t);
FuzzBody fuzzBody(const std::string& target);

}  // namespace musco::fuzz
