// From captured command lists to the sequencer's input (runtime/sequencer/parallel_api.h):
// each context's draws become work operations in order (one op of one block per draw or
// vkCmdClearAttachments: the merged list is ordered at draw granularity; in pomegranate
// mode the executor gives each draw its real block count and sequences again,
// expansion/parallel_draws.h), its
// vkCmdGraphicsBarrierPOM / SemaphorePPOM / SemaphoreVPOM become barrier and semaphore
// operations, and the objects they name become indices carrying the barrier counts and
// semaphore initial counts. A context is one command list, or several executed one after
// another (a batch submitted without VkParallelContextsSubmitInfoPOM is one serial context).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "commands.gen.h"
#include "parallel/parallel_api_objects.h"
#include "sequencer/parallel_api.h"

namespace pom {

class CommandRecorder;

struct ParallelProgramFromCommands {
  seq::ParallelProgram program;
  // Per context: the command of each ContextOp, and the command of each work op in order
  // (work block k of a context is work[k]).
  std::vector<std::vector<const CommandHeader*>> op_commands;
  std::vector<std::vector<const CommandHeader*>> work;
  // Per context: a parallel API command was found inside a secondary command buffer.
  std::vector<bool> sync_in_secondary;
  // The objects by program index.
  std::vector<VkGraphicsBarrierPOM> barriers;
  std::vector<std::shared_ptr<const GraphicsSyncObjectState>> barrier_states;
  std::vector<VkGraphicsSemaphorePOM> semaphores;
  std::vector<std::shared_ptr<const GraphicsSyncObjectState>> semaphore_states;
  // Set when a command names an object that does not exist (destroyed, or never made).
  std::string error;
};

// Context c executes the lists contexts[c] one after another; vkCmdExecuteCommands is
// followed into its secondaries.
ParallelProgramFromCommands build_parallel_program(const ParallelApiObjects& objects,
                                                   const std::vector<std::vector<const CommandRecorder*>>& contexts);

// True when the program holds no barrier or semaphore operation at all.
bool has_no_synchronisation(const ParallelProgramFromCommands& built);

// The log text for a resolution that failed: every blocked context by `context_names`,
// the command it waits in and the object by handle and name.
std::string describe_resolution_failure(const ParallelProgramFromCommands& built, const seq::Resolution& resolution,
                                        const std::vector<std::string>& context_names);

}  // namespace pom
