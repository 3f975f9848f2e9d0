#pragma once
// The global structured grid: uniform in x and z, stretched in y (vertical, gravity along -y).
// Staggered (MAC) arrangement: p and scalars at cell centres; u(i,j,k) on the face between cells
// i and i+1 (x = xf[i+1]), v(i,j,k) on the face between j and j+1 (y = yf[j+1]), w likewise.
// So u(-1,..) lies on the west boundary x = 0 and u(nx-1,..) on the east boundary x = Lx.
#include <string>
#include <vector>

namespace turbid {

// A vector indexed from -ng to n+ng-1.
struct OffsetVector {
  int ng = 0;
  std::vector<double> v;
  OffsetVector() = default;
  OffsetVector(int n, int ng_) : ng(ng_), v(n + 2 * ng_, 0.0) {}
  double& operator[](int j) { return v[j + ng]; }
  double operator[](int j) const { return v[j + ng]; }
};

struct Grid {
  int nx = 0, ny = 0, nz = 0;      // global number of cells
  int ng = 2;                      // ghost layers
  double lx = 0, ly = 0, lz = 0;   // domain lengths [m]
  double dx = 0, dz = 0;           // uniform spacings
  std::vector<double> yf;          // ny+1 face heights, yf[0] = 0, yf[ny] = ly
  double dy_uniform = 0;           // the face spacing when every cell has the same height, else 0
  OffsetVector yc;                 // cell-centre heights, ghosts mirrored about the walls
  OffsetVector dyf;                // cell heights yf[j+1]-yf[j], ghosts mirrored
  OffsetVector dyc;                // centre distance yc[j+1]-yc[j] (at face j+1)

  // Builds a grid from face positions in y.
  static Grid make(int nx, int ny, int nz, double lx, double ly, double lz, std::vector<double> y_faces);
  double cells() const { return double(nx) * ny * nz; }
  double x_centre(int i) const { return (i + 0.5) * dx; }
  double z_centre(int k) const { return (k + 0.5) * dz; }
};

// Face heights for the supported stretchings: "uniform", "tanh_bottom" (one-sided, clustered at
// the bed), "tanh_both" (two-sided, clustered at bed and top). beta > 0 sets the clustering.
std::vector<double> stretched_faces(const std::string& kind, int ny, double ly, double beta);

}  // namespace turbid
