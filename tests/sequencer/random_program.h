// Random parallel-API programs that drain (fixed seeds give fixed programs), for the
// sequencer's unit tests and the image tests of tests/parallel.
#pragma once

#include <cstdint>
#include <random>

#include "sequencer/parallel_api.h"

namespace pomtest {

// A program generated along a serial execution, so that it drains: each step appends to
// one context work (0-6 blocks), a V by one of the semaphore's producers, a P by its one
// consumer when the serial count allows it, or a barrier that all its members execute at
// this step. Barriers have 1..contexts members (count 1 included); semaphores one
// consumer context and one or two producer contexts, initial counts 0-2.
pom::seq::ParallelProgram random_program(std::mt19937& rng, uint32_t contexts);

}  // namespace pomtest
