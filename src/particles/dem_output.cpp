#include "particles/dem_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/run_dir.hpp"

namespace turbid {

ParticleWriter::ParticleWriter(std::string run_dir, MPI_Comm comm) : dir_(std::move(run_dir)), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  if (rank_ == 0) std::filesystem::create_directories(dir_ + "/particles");
  MPI_Barrier(comm_);
}

namespace {
struct Array {
  std::string name, type;
  int components;
  std::vector<char> bytes;
};
template <class T>
Array make_array(const std::string& name, const char* type, int comp, const std::vector<T>& v) {
  Array a{name, type, comp, {}};
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}
std::string snap_name(int n, int r) {
  char b[64];
  if (r < 0) std::snprintf(b, sizeof b, "snap_%05d.pvtp", n);
  else std::snprintf(b, sizeof b, "snap_%05d_r%d.vtp", n, r);
  return b;
}
}  // namespace

void ParticleWriter::write(const ParticleStore& p, double time, const FluidRelaxation* fluid, double nu) {
  const size_t n = p.n_local;
  std::vector<double> pts(3 * n), vel(3 * n), om(3 * n), dia(n), age(n);
  std::vector<int64_t> id(n);
  std::vector<int32_t> mat(n);
  std::vector<float> w(n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      pts[3 * i + k] = p.pos[i][k];
      vel[3 * i + k] = p.vel[i][k];
      om[3 * i + k] = p.omega[i][k];
    }
    dia[i] = 2 * p.radius[i];
    age[i] = time - p.t_inject[i];
    id[i] = p.id[i];
    mat[i] = p.material[i];
    w[i] = p.weight[i];
  }
  std::vector<Array> point_data = {make_array("velocity", "Float64", 3, vel), make_array("omega", "Float64", 3, om),
                                   make_array("diameter", "Float64", 1, dia), make_array("age", "Float64", 1, age),
                                   make_array("id", "Int64", 1, id),          make_array("material", "Int32", 1, mat),
                                   make_array("weight", "Float32", 1, w)};
  if (fluid && fluid->rate.size() == n) {
    std::vector<double> uf(3 * n), slip(3 * n), drag(3 * n), re(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec3 s = fluid->u_fluid[i] - p.vel[i];
      for (int k = 0; k < 3; ++k) {
        uf[3 * i + k] = fluid->u_fluid[i][k];
        slip[3 * i + k] = s[k];
        drag[3 * i + k] = p.mass(i) * fluid->rate[i] * s[k];
      }
      re[i] = nu > 0 ? norm(s) * p.real_diameter(i) / nu : 0.0;
    }
    point_data.push_back(make_array("fluid_velocity", "Float64", 3, uf));
    point_data.push_back(make_array("slip_velocity", "Float64", 3, slip));
    point_data.push_back(make_array("drag_force", "Float64", 3, drag));
    point_data.push_back(make_array("reynolds", "Float64", 1, re));
  }
  const Array points = make_array("Points", "Float64", 3, pts);
  // Vertices: one per particle, so that ParaView shows points without a filter.
  std::vector<int64_t> conn(n), offs(n);
  for (size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<int64_t>(i);
    offs[i] = static_cast<int64_t>(i + 1);
  }
  const Array ac = make_array("connectivity", "Int64", 1, conn), ao = make_array("offsets", "Int64", 1, offs);

  std::ostringstream head;
  uint64_t offset = 0;
  auto tag = [&](const Array& a) {
    head << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
         << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(uint64_t) + a.bytes.size();
  };
  head << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\""
       << n << "\" NumberOfVerts=\"" << n << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  head << "<PointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
  for (const auto& a : point_data) tag(a);
  head << "</PointData>\n<Points>\n";
  tag(points);
  head << "</Points>\n<Verts>\n";
  tag(ac);
  tag(ao);
  head << "</Verts>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  const std::string file = dir_ + "/particles/" + snap_name(count_, rank_);
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f << head.str();
    auto blob = [&](const Array& a) {
      const uint64_t len = a.bytes.size();
      f.write(reinterpret_cast<const char*>(&len), sizeof len);
      f.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
    };
    for (const auto& a : point_data) blob(a);
    blob(points);
    blob(ac);
    blob(ao);
    f << "\n</AppendedData>\n</VTKFile>\n";
    if (!f) throw std::runtime_error("cannot write " + file);
  }
  MPI_Barrier(comm_);
  if (rank_ == 0) {
    std::ostringstream pv;
    pv << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
          "header_type=\"UInt64\">\n<PPolyData GhostLevel=\"0\">\n<PPointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
    for (const auto& a : point_data)
      pv << "<PDataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
    pv << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n</PPoints>\n";
    for (int r = 0; r < size_; ++r) pv << "<Piece Source=\"" << snap_name(count_, r) << "\"/>\n";
    pv << "</PPolyData>\n</VTKFile>\n";
    write_file_atomic(dir_ + "/particles/" + snap_name(count_, -1), pv.str());
    entries_.emplace_back(time, "particles/" + snap_name(count_, -1));
    std::ostringstream pvd;
    pvd.precision(10);
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
    for (const auto& [t, f] : entries_) pvd << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
    pvd << "</Collection>\n</VTKFile>\n";
    write_file_atomic(dir_ + "/particles.pvd", pvd.str());
  }
  ++count_;
}

}  // namespace turbid
