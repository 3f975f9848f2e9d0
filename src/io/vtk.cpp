#include "io/vtk.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coupling/fluid_forces.hpp"
#include "io/collective.hpp"
#include "io/run_dir.hpp"

namespace turbid {

std::string write_rectilinear(const Grid& g, const Decomp& d, const std::string& folder, const std::string& stem,
                              const std::vector<VtkArray>& arrays) {
  const int nx = d.nxl, ny = g.ny, nz = d.nzl;
  auto piece_name = [&stem](int rank) {
    char b[16];
    std::snprintf(b, sizeof b, "_r%04d.vtr", rank);
    return stem + b;
  };
  const std::string name = stem + ".pvtr";
  std::vector<float> xs(nx + 1), ys(ny + 1), zs(nz + 1);
  for (int i = 0; i <= nx; ++i) xs[i] = float((d.i0 + i) * g.dx);
  for (int j = 0; j <= ny; ++j) ys[j] = float(g.yf[j]);
  for (int k = 0; k <= nz; ++k) zs[k] = float((d.k0 + k) * g.dz);

  char extent[160];
  std::snprintf(extent, sizeof extent, "%d %d %d %d %d %d", d.i0, d.i0 + nx, 0, ny, d.k0, d.k0 + nz);
  std::ostringstream head;
  std::uint64_t offset = 0;
  auto sized = [](std::size_t count) { return sizeof(std::uint64_t) + count * sizeof(float); };
  head << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n<RectilinearGrid WholeExtent=\""
       << 0 << " " << g.nx << " 0 " << g.ny << " 0 " << g.nz << "\">\n<Piece Extent=\"" << extent << "\">\n<CellData>\n";
  for (const VtkArray& a : arrays) {
    head << "<DataArray type=\"Float32\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
         << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sized(a.data.size());
  }
  head << "</CellData>\n<Coordinates>\n";
  for (const auto* c : {&xs, &ys, &zs}) {
    head << "<DataArray type=\"Float32\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sized(c->size());
  }
  head << "</Coordinates>\n</Piece>\n</RectilinearGrid>\n<AppendedData encoding=\"raw\">\n_";
  on_every_rank(d.comm, [&] {
    const std::string piece = folder + "/" + piece_name(d.rank);
    std::ofstream f(piece, std::ios::binary);
    const std::string h = head.str();
    f.write(h.data(), std::streamsize(h.size()));
    auto put = [&](const std::vector<float>& v) {
      const std::uint64_t bytes = v.size() * sizeof(float);
      f.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
      f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(bytes));
    };
    for (const VtkArray& a : arrays) put(a.data);
    put(xs);
    put(ys);
    put(zs);
    f << "\n</AppendedData>\n</VTKFile>\n";
    f.flush();
    if (!f) throw std::runtime_error(os_error("cannot write " + piece));
  });
  // Piece extents of all ranks, for the .pvtr.
  int mine[6] = {d.i0, d.i0 + nx, 0, ny, d.k0, d.k0 + nz};
  std::vector<int> all(6 * d.size);
  MPI_Gather(mine, 6, MPI_INT, all.data(), 6, MPI_INT, 0, d.comm);
  on_every_rank(d.comm, [&] {
    if (d.rank != 0) return;
    std::ostringstream p;
    p << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PRectilinearGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<PRectilinearGrid WholeExtent=\"0 "
      << g.nx << " 0 " << g.ny << " 0 " << g.nz << "\" GhostLevel=\"0\">\n<PCellData>\n";
    for (const VtkArray& a : arrays)
      p << "<PDataArray type=\"Float32\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
    p << "</PCellData>\n<PCoordinates>\n";
    for (int c = 0; c < 3; ++c) p << "<PDataArray type=\"Float32\"/>\n";
    p << "</PCoordinates>\n";
    for (int r = 0; r < d.size; ++r) {
      p << "<Piece Extent=\"";
      for (int m = 0; m < 6; ++m) p << all[6 * r + m] << (m < 5 ? " " : "");
      p << "\" Source=\"" << piece_name(r) << "\"/>\n";
    }
    p << "</PRectilinearGrid>\n</VTKFile>\n";
    write_file_atomic(folder + "/" + name, p.str());
  });
  return name;
}

void write_snapshot(const Simulation& sim, const std::string& dir, int n, SnapshotIndex& index) {
  const Grid& g = sim.grid;
  const Decomp& d = sim.decomp;
  const FlowState& st = sim.st;
  const int nx = d.nxl, ny = g.ny, nz = d.nzl;
  const std::string fdir = dir + "/fields";
  on_every_rank(d.comm, [&] {
    if (d.rank == 0) std::filesystem::create_directories(fdir);
  });

  std::vector<VtkArray> arrays;
  const std::size_t ncell = std::size_t(nx) * ny * nz;
  VtkArray vel{"velocity", 3, std::vector<float>(3 * ncell)};
  VtkArray p{"pressure", 1, std::vector<float>(ncell)}, nut{"nu_t", 1, std::vector<float>(ncell)};
  std::vector<VtkArray> sc;
  for (size_t s = 0; s < st.c.size(); ++s) sc.push_back(VtkArray{sim.cfg.scalars[s].name, 1, std::vector<float>(ncell)});
  std::size_t q = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++q) {
        vel.data[3 * q] = float(0.5 * (st.u(i, j, k) + st.u(i - 1, j, k)));
        vel.data[3 * q + 1] = float(0.5 * (st.v(i, j, k) + st.v(i, j - 1, k)));
        vel.data[3 * q + 2] = float(0.5 * (st.w(i, j, k) + st.w(i, j, k - 1)));
        p.data[q] = float(st.p(i, j, k));
        nut.data[q] = float(st.nu_t(i, j, k));
        for (size_t s = 0; s < sc.size(); ++s) sc[s].data[q] = float(st.c[s](i, j, k));
      }
  arrays.push_back(std::move(vel));
  arrays.push_back(std::move(p));
  arrays.push_back(std::move(nut));
  for (auto& a : sc) arrays.push_back(std::move(a));
  if (sim.particles) {
    // The particles as the grid sees them: volume fraction, and (two-way) their force on the
    // water over the last step per unit mass of water [m/s2], averaged to the cell centres.
    Field eps(nx, ny, nz, g.ng);
    particle_volume_fraction(g, d, sim.particles->dem->particles(), eps);
    VtkArray ep{"particle_volume_fraction", 1, std::vector<float>(ncell)};
    VtkArray pf{"particle_force", 3, std::vector<float>(3 * ncell)};
    const ParticleSystem& ps = *sim.particles;
    q = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i, ++q) {
          ep.data[q] = float(eps(i, j, k));
          if (!ps.two_way) continue;
          pf.data[3 * q] = float(0.5 * (ps.su(i, j, k) + ps.su(i - 1, j, k)));
          pf.data[3 * q + 1] = float(0.5 * (ps.sv(i, j, k) + ps.sv(i, j - 1, k)));
          pf.data[3 * q + 2] = float(0.5 * (ps.sw(i, j, k) + ps.sw(i, j, k - 1)));
        }
    arrays.push_back(std::move(ep));
    if (ps.two_way) arrays.push_back(std::move(pf));
  }

  char stem[32];
  std::snprintf(stem, sizeof stem, "snap_%05d", n);
  const std::string name = write_rectilinear(g, d, fdir, stem, arrays);
  on_every_rank(d.comm, [&] {
    if (d.rank != 0) return;
    index.entries.emplace_back(st.time, std::string("fields/") + name);
    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
    for (const auto& [t, file] : index.entries)
      pvd << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
    pvd << "</Collection>\n</VTKFile>\n";
    write_file_atomic(dir + "/fields.pvd", pvd.str());
  });
}

}  // namespace turbid
