#pragma once

namespace slamsim::sim {

// Routes MuJoCo's allocations through an allocator that puts every buffer of 2 MiB or more on
// a 2 MiB boundary and asks for transparent huge pages. Measured here: the living-room robot
// steps at ~10.5k or ~16k steps/s from run to run depending on whether the kernel happened to
// back mjData's 12 MB arena with huge pages; aligned, every run gets the fast case.
// Idempotent; MujocoModel calls it before its first allocation. Results are unaffected: only
// addresses change, never the arithmetic.
void installMujocoAllocator();

}  // namespace slamsim::sim
