// What produced a result: the build and the physics.
//
// kPhysicsVersion is the engine's results contract. It is raised by one in
// the same commit as any change that alters a number the engine computes
// for a valid case (a model, a default, a numerical scheme, a bug fix), and
// only then. tests/validation/physics_version_test.cc runs every example and
// compares its summary with tests/data/reference_summaries/: results that
// change without the constant being raised fail there, and so does a raised
// constant without regenerated references. Checkpoints carry it: one written
// under another physics version is refused (the run restarts from step 0),
// because its state would continue a different model.
//
// The build version is `git describe` at build time (cmake/build_version.cmake),
// for people; it changes with every commit and gates nothing.
#pragma once

#include <string>

namespace seaprop {

// 2: free surge balanced by a towing force; the wake's Doppler factor on the
//    waves' velocity at the propeller; Prohaska extrapolation below a
//    resistance table; the irregular-sea band from m0 and m2; the B-series
//    Reynolds correction faded in over 2e6..3e6; the disk's inflow through V0 = 0.
// 3: the earth-fixed wave probe's first harmonic at the wave's absolute
//    frequency ω (was the encounter frequency, which a probe at rest does not see).
inline constexpr int kPhysicsVersion = 3;

// "0.1.0+g1a2b3c4d5e6f", "v0.2.0-3-g1a2b3c4d5e6f-dirty", or "0.1.0+nogit".
const char* build_version();

// What a run records as its engine_version: "<build version> physics <N>".
std::string engine_version_text();

}  // namespace seaprop
