// The machine's schedule buffer (runtime/machine/fragment_pump.cpp), valid both as C++17
// and as GLSL 4.50 like ring_records.h: the indirect dispatch arguments of the round's
// kernels and the progress of the round, with which the device itself stops running
// rounds that cannot move anything.
//
// Within one submit nothing new enters the machine (the host pushes primitives between
// submits), so a round in which no kernel moved a record leaves every kernel's input as it
// was, and every later round of the submit would move nothing either. The kernels set
// kScheduleProgress when they consume, produce or change a record's state; the last
// fragment processor through a round (kScheduleFinished counts them) reads and clears it,
// and when it was 0 sets the groups of every kernel's dispatch to 0, so the rest of the
// submit costs a few empty indirect dispatches instead of whole rounds. The host writes
// the full arguments again before each submit. A kernel that failed to report progress
// would only end its submit early: the host's progress check is per submit.
#ifndef POM_SCHEDULE_RECORDS_H
#define POM_SCHEDULE_RECORDS_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

// VkDispatchIndirectCommand {x, y, z} of each kernel at these word offsets (byte offset 4x).
POM_CONST uint kScheduleRasterizer = 0u;  // with the texture gather (texture_gather.glsl)
POM_CONST uint kScheduleFragment = 3u;
POM_CONST uint kScheduleDispatches = 2u;  // the two above, 3 words each
POM_CONST uint kScheduleProgress = 12u;   // nonzero: a record moved in this round
POM_CONST uint kScheduleFinished = 13u;   // fragment-processor units through this round
POM_CONST uint kScheduleRoundsRun = 14u;  // rounds of this submit that ran (the statistics' rounds)
POM_CONST uint kScheduleWords = 16u;

#ifdef __cplusplus
// Dispatch k's arguments at word 3k (the fragment processor and the host rely on it).
static_assert(kScheduleRasterizer == 0 && kScheduleFragment == 3, "dispatch k at word 3k");
static_assert(kScheduleFragment + 3 <= kScheduleProgress, "dispatch arguments overlap the counters");
}  // namespace pom::records
#endif

#endif  // POM_SCHEDULE_RECORDS_H
