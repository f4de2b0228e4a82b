// VTK XML PolyData (ASCII) frames, a ParaView .pvd series and CSV time series.
#include "bulkshift/core/output.hpp"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "bulkshift/core/checkpoint.hpp"

namespace bulkshift::core {

namespace {
template <class F>
void dataArray(std::ostringstream& o, const char* name, int comps, std::size_t n, F&& f, const char* type = "Float64") {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << comps
    << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) {
    f(o, k);
    o << (k + 1 == n || (k + 1) % 6 == 0 ? "\n" : " ");
  }
  o << "        </DataArray>\n";
}
}  // namespace

void writeParticlesVtp(const std::string& path, const State& s, const std::vector<std::uint16_t>* coord) {
  const std::size_t n = s.size();
  std::ostringstream o;
  o << std::setprecision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <PolyData>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <Points>\n";
  dataArray(o, "Points", 3, n, [&](auto& os, std::size_t k) { os << s.x[k] << ' ' << s.y[k] << " 0"; });
  o << "      </Points>\n      <PointData Scalars=\"radius\">\n";
  dataArray(o, "radius", 1, n, [&](auto& os, std::size_t k) { os << s.radius[k]; });
  dataArray(o, "velocity", 3, n, [&](auto& os, std::size_t k) { os << s.vx[k] << ' ' << s.vy[k] << " 0"; });
  dataArray(o, "angular_velocity", 1, n, [&](auto& os, std::size_t k) { os << s.omega[k]; });
  dataArray(o, "kinetic_energy", 1, n, [&](auto& os, std::size_t k) {
    os << 0.5 * ((s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]) / s.invMass[k] + s.omega[k] * s.omega[k] / s.invInertia[k]);
  });
  dataArray(o, "coordination", 1, n, [&](auto& os, std::size_t k) {
    os << (coord && k < coord->size() ? (*coord)[k] : 0);
  }, "Int32");
  dataArray(o, "id", 1, n, [&](auto& os, std::size_t k) { os << s.id[k]; }, "Int64");
  o << "      </PointData>\n      <Verts>\n";
  dataArray(o, "connectivity", 1, n, [&](auto& os, std::size_t k) { os << k; }, "Int64");
  dataArray(o, "offsets", 1, n, [&](auto& os, std::size_t k) { os << k + 1; }, "Int64");
  o << "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  writeFileAtomic(path, o.str());
}

void writeWallsVtp(const std::string& path, const Model& m, const ContainerPose& pose) {
  const std::size_t ns = m.segments.size();
  std::ostringstream o;
  o << std::setprecision(9);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <PolyData>\n    <Piece NumberOfPoints=\"" << 2 * ns << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << ns
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <Points>\n";
  const Vec2& pv = m.spec.container.pivot;
  dataArray(o, "Points", 3, 2 * ns, [&](auto& os, std::size_t k) {
    const Segment& sg = m.segments[k / 2];
    const Vec2 w = pose.toWorld(k % 2 ? sg.b : sg.a, pv);
    os << w.x() << ' ' << w.y() << " 0";
  });
  o << "      </Points>\n      <CellData>\n";
  dataArray(o, "segment", 1, ns, [&](auto& os, std::size_t k) { os << k; }, "Int32");
  o << "      </CellData>\n      <Lines>\n";
  dataArray(o, "connectivity", 1, 2 * ns, [&](auto& os, std::size_t k) { os << k; }, "Int64");
  dataArray(o, "offsets", 1, ns, [&](auto& os, std::size_t k) { os << 2 * (k + 1); }, "Int64");
  o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  writeFileAtomic(path, o.str());
}

void PvdSeries::add(double time, const std::string& file) {
  m_frames.emplace_back(time, file);
  std::ostringstream o;
  o << std::setprecision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [t, f] : m_frames) o << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  writeFileAtomic(m_path, o.str());
}

struct CsvSeries::Impl {
  std::ofstream f;
};

CsvSeries::CsvSeries(const std::string& path, std::vector<std::string> columns) : m_impl(new Impl) {
  m_impl->f.open(path, std::ios::trunc);
  if (!m_impl->f) {
    delete m_impl;
    m_impl = nullptr;
    throw std::runtime_error(path + ": cannot write");
  }
  for (std::size_t k = 0; k < columns.size(); ++k) m_impl->f << (k ? "," : "") << columns[k];
  m_impl->f << '\n';
  m_impl->f << std::setprecision(10);
}
CsvSeries::~CsvSeries() { delete m_impl; }
void CsvSeries::row(const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k) m_impl->f << (k ? "," : "") << v[k];
  m_impl->f << '\n';
  m_impl->f.flush();
}

}  // namespace bulkshift::core
