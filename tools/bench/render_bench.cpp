// pom_render_bench: the end-to-end benchmark (a program, not a test). Every harness scene
// is rendered natively and through the layer in pomegranate mode in the same run, and
// the median scene time (recording, submit, execution and read-back of one rendering on
// an existing device; pipelines translated during the warm-up) is printed with the ratio
// layer / native, for each pipeline count n, plus the path the layer took (its own
// machine or the driver after a fallback).
//
//   pom_render_bench [--runs N] [--warmup W] [--steady R] [--pipelines 1,4,16] [--scene NAME]...
//
// --steady R measures the steady state instead, as applications run: each scene is
// rendered once, and every command buffer it submits through the harness is submitted R
// more times, unchanged (pom::harness::set_steady_state_repeats); a scene's time is the sum
// over its submits of the median of their repeats (uploads and read-backs included, the
// same on both sides). Scenes that submit nothing through the harness are listed as such.
// Both modes end with the geometric mean and the largest ratio over the scenes the layer
// rendered itself.
//
// The layer reads POMEGRANATE_PIPELINES once per process, so each n runs in a child
// process (this program re-executed with the setting); a child measures native and
// layer back to back, so every ratio comes from one run on one machine state.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "commands.h"
#include "layer_statistics.h"
#include "scene_common.h"

extern char** environ;

namespace {

using pom::harness::ContextOptions;
using pom::harness::GpuContext;
using pom::harness::Scene;

struct Options {
  int runs = 10;
  int warmup = 2;
  int steady = 0;  // --steady R: resubmissions per submit (0: whole renderings)
  std::vector<int> pipelines = {1, 4, 16};
  std::vector<std::string> scenes;  // empty: all
  bool child = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

// Median milliseconds of `runs` renderings of `scene` on one context, after `warmup`.
// Each rendering creates its own objects, as the scene tests do, so pipeline creation
// (and, through the layer, compute-stage creation from cached translations) is included.
double time_scene(const Scene& scene, const ContextOptions& options, const Options& o) {
  GpuContext ctx(options);
  std::vector<double> times;
  for (int i = 0; i < o.warmup + o.runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    scene.render(ctx);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (i >= o.warmup) times.push_back(ms);
  }
  return median(times);
}

// Scenes whose draws are submitted with vkQueueSubmit directly (not through
// submit_and_wait), so --steady would repeat only their read-backs.
const char* const kSubmitsOutsideHarness[] = {"submit_batches"};

// --steady: the scene's submits each repeated o.steady times; -1 when it made none through
// the harness.
double time_scene_steady(const Scene& scene, const ContextOptions& options, const Options& o) {
  for (const char* name : kSubmitsOutsideHarness)
    if (scene.name == name) return -1.0;
  GpuContext ctx(options);
  pom::harness::set_steady_state_repeats(static_cast<uint32_t>(o.steady));
  pom::harness::take_resubmit_times_ms();
  scene.render(ctx);
  pom::harness::set_steady_state_repeats(0);
  const std::vector<std::vector<double>> submits = pom::harness::take_resubmit_times_ms();
  double sum = 0;
  for (const std::vector<double>& repeats : submits) sum += median(repeats);
  return submits.empty() ? -1.0 : sum;
}

std::vector<const Scene*> selected_scenes(const Options& o) {
  std::vector<const Scene*> out;
  for (const Scene& s : pom::scenes::all_scenes())
    if (o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), s.name) != o.scenes.end()) out.push_back(&s);
  return out;
}

// Child: one line per scene, "RESULT name native_ms layer_ms path".
int run_child(const Options& o) {
  pom::scenes::route_layer_statistics();
  for (const Scene* s : selected_scenes(o)) {
    ContextOptions native, layered;
    layered.through_layer = true;
    const double native_ms = o.steady ? time_scene_steady(*s, native, o) : time_scene(*s, native, o);
    const double layer_ms = o.steady ? time_scene_steady(*s, layered, o) : time_scene(*s, layered, o);
    const pom::scenes::LayerRunSummary stats = pom::scenes::read_layer_statistics();
    const char* path = !stats.read ? "unknown" : stats.driver_passes == 0 ? "layer" : stats.layer_passes ? "mixed" : "driver";
    if (native_ms < 0 || layer_ms < 0) path = "unrepeated";  // submits outside the harness
    std::printf("RESULT %s %.3f %.3f %s\n", s->name.c_str(), native_ms, layer_ms, path);
    std::fflush(stdout);
  }
  return 0;
}

struct Row {
  double native_ms = 0;         // from the first pipeline count's run
  std::map<int, double> ratio;  // layer / native, per n, each from one child run
  std::string path;
};

bool run_parent_for(const Options& o, int n, const char* self, std::map<std::string, Row>* rows) {
  std::vector<std::string> args = {self, "--child", "--runs", std::to_string(o.runs), "--warmup", std::to_string(o.warmup)};
  if (o.steady > 0) {  // 0: whole renderings (the child refuses --steady 0)
    args.push_back("--steady");
    args.push_back(std::to_string(o.steady));
  }
  for (const std::string& s : o.scenes) {
    args.push_back("--scene");
    args.push_back(s);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "POMEGRANATE_PIPELINES=", 22) && std::strncmp(*e, "POMEGRANATE_MODE=", 17) &&
        std::strncmp(*e, "POMEGRANATE_STATS=", 18))
      env_strings.push_back(*e);
  env_strings.push_back("POMEGRANATE_PIPELINES=" + std::to_string(n));
  env_strings.push_back("POMEGRANATE_MODE=pomegranate");
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    std::fprintf(stderr, "pom_render_bench: cannot run %s: %s\n", self, std::strerror(spawned));
    return false;
  }
  FILE* in = fdopen(pipe_fds[0], "r");
  char line[512];
  while (in && std::fgets(line, sizeof line, in)) {
    char name[128], path[32];
    double native_ms = 0, layer_ms = 0;
    if (std::sscanf(line, "RESULT %127s %lf %lf %31s", name, &native_ms, &layer_ms, path) != 4) continue;
    Row& row = (*rows)[name];
    if (row.native_ms == 0) row.native_ms = native_ms;
    if (native_ms > 0 && layer_ms > 0) row.ratio[n] = layer_ms / native_ms;
    row.path = path;
    std::fprintf(stderr, "  n=%d %-28s native %8.2f ms  layer %8.2f ms  (%s)\n", n, name, native_ms, layer_ms, path);
  }
  if (in) std::fclose(in);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int run_parent(const Options& o, const char* self) {
  std::map<std::string, Row> rows;
  for (int n : o.pipelines) {
    std::fprintf(stderr, "pom_render_bench: n = %d (%d runs after %d warm-up each) ...\n", n, o.runs, o.warmup);
    if (!run_parent_for(o, n, self, &rows)) {
      std::fprintf(stderr, "pom_render_bench: the run for n = %d failed\n", n);
      return 1;
    }
  }
  std::printf(o.steady ? "\nSteady state: median time of a submit repeated %d times, summed per scene, layer / native "
                         "(same run per n; lavapipe on this machine)\n\n"
                       : "\nMedian scene time, layer / native (same run per n; lavapipe on this machine)\n\n",
              o.steady);
  std::printf("| scene | native ms |");
  for (int n : o.pipelines) std::printf(" n=%d |", n);
  std::printf(" path |\n|---|---|");
  for (size_t i = 0; i < o.pipelines.size(); ++i) std::printf("---|");
  std::printf("---|\n");
  for (const auto& [name, row] : rows) {
    std::printf("| %s | %.2f |", name.c_str(), row.native_ms);
    for (int n : o.pipelines) {
      auto it = row.ratio.find(n);
      if (it == row.ratio.end()) std::printf(" - |");
      else std::printf(" %.1fx |", it->second);
    }
    std::printf(" %s |\n", row.path.c_str());
  }
  // Over the scenes the machine rendered: the figure issue 15's acceptance reads.
  std::printf("\n| over the scenes the layer rendered | scenes |");
  for (int n : o.pipelines) std::printf(" n=%d |", n);
  std::printf("\n|---|---|");
  for (size_t i = 0; i < o.pipelines.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const char* what : {"geometric mean", "largest"}) {
    const bool mean = what[0] == 'g';
    int scenes = 0;
    std::string cells;
    for (int n : o.pipelines) {
      double log_sum = 0, most = 0;
      int count = 0;
      for (const auto& [name, row] : rows) {
        auto it = row.ratio.find(n);
        if (row.path != "layer" || it == row.ratio.end()) continue;
        log_sum += std::log(it->second);
        most = std::max(most, it->second);
        ++count;
      }
      scenes = std::max(scenes, count);
      char cell[32];
      std::snprintf(cell, sizeof cell, " %.1fx |", count ? (mean ? std::exp(log_sum / count) : most) : 0.0);
      cells += cell;
    }
    std::printf("| %s | %d |%s\n", what, scenes, cells.c_str());
  }
  return 0;
}

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--child") {
      o->child = true;
    } else if (a == "--steady") {
      const char* v = value();
      if (!v || std::atoi(v) < 1) return false;
      o->steady = std::atoi(v);
    } else if (a == "--runs" || a == "--warmup") {
      const char* v = value();
      if (!v || std::atoi(v) < (a == "--runs" ? 1 : 0)) return false;
      (a == "--runs" ? o->runs : o->warmup) = std::atoi(v);
    } else if (a == "--scene") {
      const char* v = value();
      if (!v) return false;
      o->scenes.push_back(v);
    } else if (a == "--pipelines") {
      const char* v = value();
      if (!v) return false;
      o->pipelines.clear();
      for (const char* p = v; *p;) {
        const int n = std::atoi(p);
        if (n < 1 || n > 64) return false;
        o->pipelines.push_back(n);
        p = std::strchr(p, ',');
        if (!p) break;
        ++p;
      }
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::fprintf(stderr, "usage: pom_render_bench [--runs N] [--warmup W] [--steady R] [--pipelines 1,4,16] [--scene NAME]...\n");
    return 2;
  }
  try {
    return o.child ? run_child(o) : run_parent(o, "/proc/self/exe");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pom_render_bench: %s\n", e.what());
    return 1;
  }
}
