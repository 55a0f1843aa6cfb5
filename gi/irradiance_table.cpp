// Writing the per-point irradiance table.
#include "gi/irradiance_table.h"

#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.h"
#include "io/npy_writer.h"

namespace nusselt::gi {
namespace {

template <class T>
std::vector<T> rows_of(const scene::FlatScene& scene, const Solution& solution) {
  std::vector<T> out;
  out.reserve(scene.points.size() * 12);
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const auto& p = scene.points[i];
    for (const glm::vec3& v : {p.position, p.normal, solution.irradiance[i], solution.radiance[i]})
      out.insert(out.end(), {T(v.x), T(v.y), T(v.z)});
  }
  return out;
}

}  // namespace

void write_irradiance_table(const std::filesystem::path& path, const scene::FlatScene& scene,
                            const Solution& solution, Precision precision) {
  if (solution.irradiance.size() != scene.points.size())
    throw std::invalid_argument("the solution does not belong to this scene");
  const std::string ext = path.extension().string();
  std::string bytes;
  if (ext == ".npy") {
    bytes = precision == Precision::Float64 ? io::npy_bytes(rows_of<double>(scene, solution), scene.points.size(), 12)
                                            : io::npy_bytes(rows_of<float>(scene, solution), scene.points.size(), 12);
  } else if (ext == ".csv") {
    bytes = std::string(kIrradianceColumns) + "\n";
    const std::vector<double> values = rows_of<double>(scene, solution);
    for (std::size_t r = 0; r < scene.points.size(); ++r) {
      for (std::size_t c = 0; c < 12; ++c) {
        // Shortest round-trip decimal of the float the kernel produced.
        bytes += fmt::format("{}{}", c ? " " : "", float(values[r * 12 + c]));
      }
      bytes += '\n';
    }
  } else {
    throw std::invalid_argument(fmt::format("{}: the output must end in .npy or .csv", path.string()));
  }
  io::write_file_atomically(path, bytes);
}

}  // namespace nusselt::gi
