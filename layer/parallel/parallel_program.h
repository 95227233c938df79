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
  // Per context: each render pass instance's end command in its primary list, and how
  // many operations the context has before it.
  struct PassEnd {
    const CommandHeader* command = nullptr;
    size_t ops_before = 0;
  };
  std::vector<std::vector<PassEnd>> pass_ends;
  // Barriers add_instance_boundaries() added (the last ones of `barriers`).
  uint32_t instance_barriers = 0;
};

// Context c executes the lists contexts[c] one after another; vkCmdExecuteCommands is
// followed into its secondaries.
ParallelProgramFromCommands build_parallel_program(const ParallelApiObjects& objects,
                                                   const std::vector<std::vector<const CommandRecorder*>>& contexts);

// Contexts with several render pass instances are merged instance by instance: the k-th
// instances of all contexts form the k-th merged pass, executed before the (k+1)-th. So
// that the schedule can be cut into those passes, each end of an instance but the last
// becomes an implicit barrier of every context that has instances (the layer's own
// barrier, without a handle). Empty, or why the contexts cannot be merged that way: they
// hold different numbers of render pass instances.
std::string add_instance_boundaries(ParallelProgramFromCommands* built);

// True when the program holds no barrier or semaphore operation at all.
bool has_no_synchronisation(const ParallelProgramFromCommands& built);

// The log text for a resolution that failed: every blocked context by `context_names`,
// the command it waits in and the object by handle and name.
std::string describe_resolution_failure(const ParallelProgramFromCommands& built, const seq::Resolution& resolution,
                                        const std::vector<std::string>& context_names);

}  // namespace pom
