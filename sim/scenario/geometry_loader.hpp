// Loading world geometry files (format: worlds/README.md). Convenience furniture (chairs, tables,
// boxes) is expanded into posts and solids; every error names file:line:col, the key and what is
// expected (through core/config's MapReader).
#pragma once

#include <string>

#include "core/config/yaml_reader.hpp"
#include "sim/scenario/geometry.hpp"

namespace mwf::world {

// Loads and validates a world geometry file; throws config::ConfigError on any problem.
Geometry LoadGeometry(const std::string& path);
// Same for an already parsed document (tests, in-memory worlds).
Geometry ParseGeometry(const config::Document& doc);

}  // namespace mwf::world
