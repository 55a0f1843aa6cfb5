// The table `nusselt irradiance` writes: one row per point, columns
// x y z nx ny nz Er Eg Eb Lr Lg Lb (position, normal, irradiance E, outgoing radiance L), as
// .npy (float32, or float64 on request) or as .csv with that header line.
#pragma once
#include <filesystem>

#include "gi/irradiance_solver.h"

namespace nusselt::gi {

enum class Precision { Float32, Float64 };

inline constexpr const char* kIrradianceColumns = "x y z nx ny nz Er Eg Eb Lr Lg Lb";

// Chooses the format by extension (.npy or .csv) and writes atomically; throws
// std::invalid_argument for another extension and io::IoError if writing fails.
void write_irradiance_table(const std::filesystem::path& path, const scene::FlatScene& scene,
                            const Solution& solution, Precision precision = Precision::Float32);

}  // namespace nusselt::gi
