#pragma once
/// \file output.hpp
/// VTK PolyData frames (.vtp, appended raw binary) of the particles (radius, velocity,
/// angular velocity, kinetic energy, coordination number, id) and of the walls, with a
/// ParaView .pvd series; CSV time series.
#include <string>
#include <vector>

#include "bulkshift/core/step.hpp"

namespace bulkshift::core {

void writeParticlesVtp(const std::string& path, const State& s, const std::vector<std::uint16_t>* coordination);
void writeWallsVtp(const std::string& path, const Model& m, const ContainerPose& pose);

/// A .pvd collection, rewritten (atomically) each time a frame is added.
class PvdSeries {
 public:
  explicit PvdSeries(std::string path) : m_path(std::move(path)) {}
  void add(double time, const std::string& file);
 private:
  std::string m_path;
  std::vector<std::pair<double, std::string>> m_frames;
};

/// A CSV time series with named columns; rows are appended and flushed.
class CsvSeries {
 public:
  CsvSeries(const std::string& path, std::vector<std::string> columns);
  ~CsvSeries();
  void row(const std::vector<double>& values);
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
 private:
  struct Impl;
  Impl* m_impl;
};

}  // namespace bulkshift::core
