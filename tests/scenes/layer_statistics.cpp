// Reading the layer's statistics for the scene tests (layer_statistics.h).
#include "layer_statistics.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace pom::scenes {
namespace {

std::string statistics_path() {
  const char* p = std::getenv("POMEGRANATE_STATS");
  return p ? p : "";
}

uint64_t sum(const nlohmann::json& units, const char* field) {
  uint64_t total = 0;
  for (const nlohmann::json& u : units) total += u.at(field).get<uint64_t>();
  return total;
}

}  // namespace

bool pomegranate_mode_run() {
  const char* mode = std::getenv("POMEGRANATE_MODE");
  return !mode || std::strcmp(mode, "pomegranate") == 0;  // pomegranate is the layer's default
}

void route_layer_statistics() {
  if (!pomegranate_mode_run() || !statistics_path().empty()) return;
  const char* artifacts = std::getenv("POMEGRANATE_TEST_ARTIFACTS");
  const std::string dir = artifacts ? artifacts : "/tmp";
  std::error_code ignored;  // a missing directory shows up as the layer's write error
  std::filesystem::create_directories(dir, ignored);
  const std::string path = dir + "/layer-stats-" + std::to_string(getpid()) + ".json";
  setenv("POMEGRANATE_STATS", path.c_str(), 1);
}

LayerRunSummary read_layer_statistics() {
  LayerRunSummary s;
  const std::string path = statistics_path();
  std::ifstream file(path);
  if (path.empty() || !file) {
    s.error = "no statistics file at '" + path + "'";
    return s;
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(file);
    for (const nlohmann::json& pass : doc.at("render_passes")) {
      if (pass.at("rendered_by") == "driver") {
        ++s.driver_passes;
        s.fallback_reasons.push_back(pass.at("fallback_reason").get<std::string>());
        continue;
      }
      ++s.layer_passes;
      const std::string where = "render pass " + std::to_string(pass.at("index").get<int>()) + ": ";
      const uint64_t raster_quads = sum(pass.at("rasterizers"), "quads");
      const uint64_t shaded_quads = sum(pass.at("textures"), "quads");
      const uint64_t killed = sum(pass.at("textures"), "killed_quads");
      const uint64_t merged_quads = sum(pass.at("fragments"), "quads");
      const uint64_t raster_fragments = sum(pass.at("rasterizers"), "fragments");
      const uint64_t shaded_fragments = sum(pass.at("textures"), "fragments");
      if (raster_quads != shaded_quads)
        s.invariant_failures.push_back(where + "rasterizers made " + std::to_string(raster_quads) +
                                       " quads, texture processors shaded " + std::to_string(shaded_quads));
      if (raster_fragments != shaded_fragments)
        s.invariant_failures.push_back(where + "rasterizers made " + std::to_string(raster_fragments) +
                                       " fragments, texture processors shaded " + std::to_string(shaded_fragments));
      if (shaded_quads != merged_quads + killed)
        s.invariant_failures.push_back(where + std::to_string(shaded_quads) + " quads shaded, " +
                                       std::to_string(merged_quads) + " merged + " + std::to_string(killed) +
                                       " fully discarded");
      const nlohmann::json& traffic = pass.at("traffic");
      uint64_t by_type = 0;
      for (const char* type : {"geometry_bytes", "sequencer_bytes", "texture_bytes", "fragment_bytes", "display_bytes"})
        by_type += traffic.at(type).get<uint64_t>();
      if (traffic.at("total_bytes").get<uint64_t>() != by_type)
        s.invariant_failures.push_back(where + "traffic total " + std::to_string(traffic.at("total_bytes").get<uint64_t>()) +
                                       " bytes, the types sum to " + std::to_string(by_type));
      // Every network's high-water mark lies within its capacity, and a ring that carried
      // quads held at least one.
      for (const char* network : {"primitive", "texture", "fragment"}) {
        const nlohmann::json& fill = pass.at("rings").at(network);
        const uint64_t high_water = fill.at("high_water").get<uint64_t>(), capacity = fill.at("capacity").get<uint64_t>();
        if (high_water > capacity || fill.at("mean_high_water").get<double>() > double(high_water))
          s.invariant_failures.push_back(where + network + " rings: high-water mark " + std::to_string(high_water) +
                                         " (mean " + std::to_string(fill.at("mean_high_water").get<double>()) +
                                         ") beyond the capacity " + std::to_string(capacity));
        if (raster_quads > 0 && high_water == 0)
          s.invariant_failures.push_back(where + network + " rings carried quads but their high-water mark is 0");
      }
      // Texture traffic is the texel-block requests, each a 1-flit request and a 4-flit
      // reply of 20 bytes a flit; a quad asks for at most one block per pixel and sample.
      const uint64_t texel_requests = sum(pass.at("textures"), "texel_requests");
      if (traffic.at("texture_bytes").get<uint64_t>() != texel_requests * 5 * 20)
        s.invariant_failures.push_back(where + "texture traffic " + std::to_string(traffic.at("texture_bytes").get<uint64_t>()) +
                                       " bytes for " + std::to_string(texel_requests) + " texel-block requests");
      if (pass.at("rasterizers").size() != doc.at("pipelines").get<size_t>())
        s.invariant_failures.push_back(where + "unit count differs from the pipeline count");
    }
  } catch (const std::exception& e) {
    s.error = "cannot parse " + path + ": " + e.what();
    return s;
  }
  s.read = true;
  return s;
}

}  // namespace pom::scenes
