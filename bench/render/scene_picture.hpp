// scene.png of a simulated run: the world, the robot's true path, people's paths and the scan that
// saw people best, its points coloured by ground-truth label (rendered headless). The simulator
// records (sim/record's PathRecorder); bench draws. Declared in mwf::sim, where its callers
// (bench/cli/cmd_sim.cpp, cmd_run.cpp) name it.
#pragma once

#include <string>

#include "sim/engine/sim_config.hpp"
#include "sim/record/recorders.hpp"
#include "sim/scenario/scenario.hpp"

namespace mwf::sim {

// Draws the picture and writes it as a PNG; throws render::RenderError on failure.
void DrawScenePicture(const scenario::Scenario& sc, const SimConfig& config, const PathRecorder& paths,
                      const std::string& png_path);

}  // namespace mwf::sim
