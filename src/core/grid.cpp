#include "core/grid.hpp"

#include <cmath>
#include <stdexcept>

namespace turbid {

Grid Grid::make(int nx, int ny, int nz, double lx, double ly, double lz, std::vector<double> y_faces) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.lx = lx;
  g.ly = ly;
  g.lz = lz;
  g.dx = lx / nx;
  g.dz = lz / nz;
  if (int(y_faces.size()) != ny + 1) throw std::invalid_argument("grid: need ny+1 face heights");
  g.yf = std::move(y_faces);
  g.yc = OffsetVector(ny, g.ng);
  g.dyf = OffsetVector(ny, g.ng);
  g.dyc = OffsetVector(ny, g.ng);
  for (int j = 0; j < ny; ++j) {
    g.dyf[j] = g.yf[j + 1] - g.yf[j];
    g.yc[j] = 0.5 * (g.yf[j] + g.yf[j + 1]);
  }
  // Ghost cells mirror the interior about the bottom and top faces, so that a ghost value set
  // to -interior places a zero exactly on the wall.
  for (int m = 1; m <= g.ng; ++m) {
    g.dyf[-m] = g.dyf[m - 1];
    g.yc[-m] = -g.yc[m - 1];
    g.dyf[ny - 1 + m] = g.dyf[ny - m];
    g.yc[ny - 1 + m] = 2.0 * ly - g.yc[ny - m];
  }
  for (int j = -g.ng; j < ny + g.ng - 1; ++j) g.dyc[j] = g.yc[j + 1] - g.yc[j];
  g.dyc[ny + g.ng - 1] = g.dyc[ny + g.ng - 2];
  g.dy_uniform = ly / ny;
  for (int j = 0; j < ny; ++j)
    if (std::abs(g.dyf[j] - g.dy_uniform) > 1e-12 * g.dy_uniform) g.dy_uniform = 0;
  return g;
}

std::vector<double> stretched_faces(const std::string& kind, int ny, double ly, double beta) {
  std::vector<double> f(ny + 1);
  for (int j = 0; j <= ny; ++j) {
    const double eta = double(j) / ny;
    if (kind == "uniform") {
      f[j] = ly * eta;
    } else if (kind == "tanh_bottom") {
      f[j] = ly * (1.0 + std::tanh(beta * (eta - 1.0)) / std::tanh(beta));
    } else if (kind == "tanh_both") {
      f[j] = 0.5 * ly * (1.0 + std::tanh(beta * (2.0 * eta - 1.0)) / std::tanh(beta));
    } else {
      throw std::invalid_argument("unknown stretching " + kind);
    }
  }
  f[0] = 0.0;
  f[ny] = ly;
  return f;
}

}  // namespace turbid
