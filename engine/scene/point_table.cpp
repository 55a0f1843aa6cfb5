// Writing the per-point table.
#include "engine/scene/point_table.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/io/atomic_file.h"
#include "engine/io/npy_writer.h"

namespace nusselt::scene {
namespace {

template <class T>
std::vector<T> rows_of(const FlatScene& scene, const PointValues& values, std::size_t columns) {
  std::vector<T> out;
  out.reserve(scene.points.size() * columns);
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const auto& p = scene.points[i];
    for (const glm::vec3& v : {p.position, p.normal, values.irradiance[i], values.radiance[i]})
      out.insert(out.end(), {T(v.x), T(v.y), T(v.z)});
    if (values.standard_error) {
      const glm::vec3& e = (*values.standard_error)[i];
      out.insert(out.end(), {T(e.x), T(e.y), T(e.z)});
    }
  }
  return out;
}

}  // namespace

void write_point_table(const std::filesystem::path& path, const FlatScene& scene, const PointValues& values,
                       Precision precision) {
  const std::size_t n = scene.points.size();
  if (values.irradiance.size() != n || values.radiance.size() != n ||
      (values.standard_error && values.standard_error->size() != n))
    throw std::invalid_argument("the values do not belong to this scene: one per point is needed");
  // Every table of values leaves through here (irradiance, reference, game): none with a NaN
  // or an infinity in it, whatever computed them.
  auto finite = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(values.irradiance[i]) || !finite(values.radiance[i]) ||
        (values.standard_error && !finite((*values.standard_error)[i])))
      throw std::runtime_error(fmt::format("{}: point {} has a non-finite value; nothing written", path.string(), i));
  const std::size_t columns = values.standard_error ? 15 : 12;
  const std::string ext = path.extension().string();
  std::string bytes;
  if (ext == ".npy") {
    bytes = precision == Precision::Float64 ? io::npy_bytes(rows_of<double>(scene, values, columns), n, columns)
                                            : io::npy_bytes(rows_of<float>(scene, values, columns), n, columns);
  } else if (ext == ".csv") {
    bytes = std::string(kPointColumns) + (values.standard_error ? std::string(" ") + kStandardErrorColumns : "") + "\n";
    const std::vector<double> cells = rows_of<double>(scene, values, columns);
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < columns; ++c) {
        // Shortest round-trip decimal of the float that was computed.
        bytes += fmt::format("{}{}", c ? " " : "", float(cells[r * columns + c]));
      }
      bytes += '\n';
    }
  } else {
    throw std::invalid_argument(fmt::format("{}: the output must end in .npy or .csv", path.string()));
  }
  io::write_file_atomically(path, bytes);
}

}  // namespace nusselt::scene
