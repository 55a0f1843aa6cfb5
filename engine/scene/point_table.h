// The per-point table `nusselt irradiance` and `nusselt reference` write: one row per point of a
// flattened scene, columns x y z nx ny nz Er Eg Eb Lr Lg Lb (position, normal, irradiance E,
// outgoing radiance L), and for a Monte Carlo reference sEr sEg sEb (the standard error of E), as
// .npy (float32, or float64 on request) or as .csv with the column names as its header line.
#pragma once
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/flatten.h"

namespace nusselt::scene {

enum class Precision { Float32, Float64 };

inline constexpr const char* kPointColumns = "x y z nx ny nz Er Eg Eb Lr Lg Lb";
inline constexpr const char* kStandardErrorColumns = "sEr sEg sEb";

// What is known per point, parallel to the scene's points.
struct PointValues {
  const std::vector<glm::vec3>& irradiance;
  const std::vector<glm::vec3>& radiance;
  const std::vector<glm::vec3>* standard_error = nullptr;  // adds the three sE columns
};

// Chooses the format by extension (.npy or .csv) and writes atomically; refuses (runtime_error,
// nothing written) a table with a non-finite value; throws
// std::invalid_argument for another extension or values of another length, and io::IoError if
// writing fails.
void write_point_table(const std::filesystem::path& path, const FlatScene& scene, const PointValues& values,
                       Precision precision = Precision::Float32);

}  // namespace nusselt::scene
