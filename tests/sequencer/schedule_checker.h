// An independent check of a schedule against the parallel API's semantics, written from
// the paper's definitions and not from the resolver: program order per context; every
// block once; for each semaphore, at every point of the schedule the P operations passed
// never exceed the initial count plus the V operations reached; for each barrier
// generation, no participant passes the barrier before every participant has reached it.
#pragma once

#include <string>

#include "sequencer/parallel_api.h"
#include "sequencer/sequencer.h"

namespace pomtest {

// Empty when the schedule is valid, else the first violation found.
std::string check_schedule(const pom::seq::ParallelProgram& program, const pom::seq::Resolution& resolution,
                           const pom::seq::Schedule& schedule);

}  // namespace pomtest
