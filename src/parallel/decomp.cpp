#include "parallel/decomp.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace turbid {

void split_evenly(int n, int p, std::vector<int>& start, std::vector<int>& count) {
  start.resize(p);
  count.resize(p);
  int s = 0;
  for (int r = 0; r < p; ++r) {
    count[r] = n / p + (r < n % p ? 1 : 0);
    start[r] = s;
    s += count[r];
  }
}

// The automatic process grid of the first versions: split x, and move factors to z while x
// has fewer than 2 ng cells per rank.
void x_first_process_grid(const Grid& g, int size, int& px, int& pz) {
  px = size;
  pz = 1;
  while (px > 1 && g.nx / px < 2 * g.ng) {
    int f = 2;
    while (px % f) ++f;
    px /= f;
    pz *= f;
  }
}

// The automatic process grid px x pz = size: the one with the cheapest halo exchange per rank,
// among those that leave every rank at least 2 ng cells along each split axis (failing that, at
// least ng, what make_decomp accepts; failing both, the x-first rule, which make_decomp then
// refuses). An x halo is ng strided values per (j, k) row that are packed and unpacked, a z halo
// whole contiguous planes sent in place; per unit of halo the x exchange cost about four times
// the z exchange (measured on 2 ranks, bench/RESULTS.md 2026-12-15: 80 x 80 and 40 x 160 (x, z)
// cells ran faster split in z, 288 x 8 split in x, 160 x 40 alike), so the cost is 4 nz/pz for
// a split x plus nx/px for a split z (the ny of both cancels). A tie keeps the larger px.
void auto_process_grid(const Grid& g, int size, int& px, int& pz) {
  x_first_process_grid(g, size, px, pz);
  for (const int need : {2 * g.ng, g.ng}) {
    double best = -1.0;
    for (int x = size; x >= 1; --x) {
      if (size % x) continue;
      const int z = size / x;
      if ((x > 1 && g.nx / x < need) || (z > 1 && g.nz / z < need)) continue;
      const double cost = (x > 1 ? 4.0 * g.nz / z : 0.0) + (z > 1 ? double(g.nx) / x : 0.0);
      if (best < 0.0 || cost < best) {
        best = cost;
        px = x;
        pz = z;
      }
    }
    if (best >= 0.0) return;
  }
}

std::string resolve_process_grid(const Grid& g, int size, int& px, int& pz) {
  if (px <= 0 && pz <= 0) {
    auto_process_grid(g, size, px, pz);
  } else if (px <= 0) {
    px = size / pz;
  } else if (pz <= 0) {
    pz = size / px;
  }
  const std::string layout = "a " + std::to_string(px) + " x " + std::to_string(pz) + " process grid";
  if (px * pz != size) return layout + ", which does not match the " + std::to_string(size) + " ranks of the run";
  auto split = [&](int axis, int n, int p) {
    return layout + ", which splits grid.cells[" + std::to_string(axis) + "] = " + std::to_string(n) + " over " +
           std::to_string(p) + " ranks, fewer than " + std::to_string(g.ng) + " cells per rank";
  };
  if (g.nx / px < g.ng) return split(0, g.nx, px);
  if (g.nz / pz < 1 || (pz > 1 && g.nz / pz < g.ng)) return split(2, g.nz, pz);
  return "";
}

Decomp make_decomp(MPI_Comm world, const Grid& g, bool periodic_x, bool periodic_z, int px, int pz) {
  Decomp d;
  int size = 1;
  MPI_Comm_size(world, &size);
  const std::string why = resolve_process_grid(g, size, px, pz);
  if (!why.empty()) throw std::runtime_error(why);
  int dims[2] = {px, pz};
  int periods[2] = {periodic_x ? 1 : 0, periodic_z ? 1 : 0};
  MPI_Cart_create(world, 2, dims, periods, 0, &d.comm);
  MPI_Comm_rank(d.comm, &d.rank);
  d.size = size;
  d.px = px;
  d.pz = pz;
  int coords[2];
  MPI_Cart_coords(d.comm, d.rank, 2, coords);
  d.cx = coords[0];
  d.cz = coords[1];
  d.periodic_x = periodic_x;
  d.periodic_z = periodic_z;
  MPI_Cart_shift(d.comm, 0, 1, &d.west, &d.east);
  MPI_Cart_shift(d.comm, 1, 1, &d.south, &d.north);
  int keep_x[2] = {1, 0}, keep_z[2] = {0, 1};
  MPI_Cart_sub(d.comm, keep_x, &d.comm_x);
  MPI_Cart_sub(d.comm, keep_z, &d.comm_z);
  split_evenly(g.nx, px, d.x_start, d.x_count);
  split_evenly(g.nz, pz, d.z_start, d.z_count);
  d.i0 = d.x_start[d.cx];
  d.nxl = d.x_count[d.cx];
  d.k0 = d.z_start[d.cz];
  d.nzl = d.z_count[d.cz];
  return d;
}

void free_decomp(Decomp& d) {
  for (MPI_Comm* c : {&d.comm_x, &d.comm_z, &d.comm})
    if (*c != MPI_COMM_NULL) MPI_Comm_free(c);
}

namespace {

// x: slabs of ng planes i = const, spanning all j (ghosts too) and interior k; strided, packed
// into the decomposition's buffers.
void exchange_x(const Decomp& d, Field& f) {
  const int ng = f.ng, n = f.nx;
  const int jlo = -ng, jhi = f.ny + ng;
  if (d.px == 1 && d.periodic_x) {
    // One rank spans the periodic direction: wrap locally (source offsets computed once; the
    // modulo also covers n < ng).
    int src_lo[8], src_hi[8];
    if (ng > 8) throw std::logic_error("exchange_x: more than 8 ghost layers");
    for (int g = 1; g <= ng; ++g) {
      src_lo[g - 1] = ((-g) % n + n) % n;
      src_hi[g - 1] = (n - 1 + g) % n;
    }
    for (int k = 0; k < f.nz; ++k)
      for (int j = jlo; j < jhi; ++j) {
        double* row = &f(0, j, k);
        for (int g = 1; g <= ng; ++g) {
          row[-g] = row[src_lo[g - 1]];
          row[n - 1 + g] = row[src_hi[g - 1]];
        }
      }
    return;
  }
  if (d.west == MPI_PROC_NULL && d.east == MPI_PROC_NULL) return;  // nothing to exchange
  const std::size_t slab = std::size_t(ng) * (jhi - jlo) * f.nz;
  std::vector<double>& buf = d.halo_buffer;
  if (buf.size() < 4 * slab) buf.resize(4 * slab);
  double *send_lo = buf.data(), *send_hi = send_lo + slab, *recv_lo = send_hi + slab, *recv_hi = recv_lo + slab;
  auto pack = [&](double* b, int m0) {
    for (int k = 0; k < f.nz; ++k)
      for (int j = jlo; j < jhi; ++j) {
        const double* row = &f(m0, j, k);
        for (int m = 0; m < ng; ++m) *b++ = row[m];
      }
  };
  auto unpack = [&](const double* b, int m0) {
    for (int k = 0; k < f.nz; ++k)
      for (int j = jlo; j < jhi; ++j) {
        double* row = &f(m0, j, k);
        for (int m = 0; m < ng; ++m) row[m] = *b++;
      }
  };
  pack(send_lo, 0);
  pack(send_hi, n - ng);
  // Both directions at once (not one Sendrecv after the other).
  MPI_Request req[4];
  MPI_Irecv(recv_hi, int(slab), MPI_DOUBLE, d.east, 10, d.comm, &req[0]);
  MPI_Irecv(recv_lo, int(slab), MPI_DOUBLE, d.west, 20, d.comm, &req[1]);
  MPI_Isend(send_lo, int(slab), MPI_DOUBLE, d.west, 10, d.comm, &req[2]);
  MPI_Isend(send_hi, int(slab), MPI_DOUBLE, d.east, 20, d.comm, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
  if (d.west != MPI_PROC_NULL) unpack(recv_lo, -ng);
  if (d.east != MPI_PROC_NULL) unpack(recv_hi, n);
}

// z: slabs of ng whole k-planes (all i and j, ghosts included), contiguous in memory, sent and
// received in place.
void exchange_z(const Decomp& d, Field& f) {
  const int ng = f.ng, n = f.nz;
  const std::size_t plane = std::size_t(f.sz);
  auto plane_at = [&](int k) { return f.data() + std::size_t(k + ng) * plane; };
  if (d.pz == 1 && d.periodic_z) {
    // One rank spans z: copy planes (this also covers n < ng, e.g. nz = 1).
    for (int g = 1; g <= ng; ++g) {
      std::copy_n(plane_at(((-g) % n + n) % n), plane, plane_at(-g));
      std::copy_n(plane_at((n - 1 + g) % n), plane, plane_at(n - 1 + g));
    }
    return;
  }
  if (d.south == MPI_PROC_NULL && d.north == MPI_PROC_NULL) return;
  const int count = int(ng * plane);
  // Both directions at once (not one Sendrecv after the other).
  MPI_Request req[4];
  MPI_Irecv(plane_at(n), count, MPI_DOUBLE, d.north, 11, d.comm, &req[0]);
  MPI_Irecv(plane_at(-ng), count, MPI_DOUBLE, d.south, 21, d.comm, &req[1]);
  MPI_Isend(plane_at(0), count, MPI_DOUBLE, d.south, 11, d.comm, &req[2]);
  MPI_Isend(plane_at(n - ng), count, MPI_DOUBLE, d.north, 21, d.comm, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
}

void exchange_dir(const Decomp& d, Field& f, int dir) {
  if (dir == 0) exchange_x(d, f);
  else exchange_z(d, f);
}

}  // namespace

void exchange_halo(const Decomp& d, Field& f) {
  exchange_dir(d, f, 0);
  exchange_dir(d, f, 1);
}
void exchange_halo_x(const Decomp& d, Field& f) { exchange_dir(d, f, 0); }
void exchange_halo_z(const Decomp& d, Field& f) { exchange_dir(d, f, 1); }

namespace {

void reverse_sum_z(const Decomp& d, Field& f) {
  const int ng = f.ng, n = f.nz;
  const std::size_t plane = std::size_t(f.sz);
  auto plane_at = [&](int k) { return f.data() + std::size_t(k + ng) * plane; };
  auto add_into = [&](double* to, const double* from) {
    for (std::size_t q = 0; q < plane; ++q) to[q] += from[q];
  };
  if (d.pz == 1 && d.periodic_z) {
    for (int g = 1; g <= ng; ++g) {
      add_into(plane_at(((-g) % n + n) % n), plane_at(-g));
      add_into(plane_at((n - 1 + g) % n), plane_at(n - 1 + g));
      std::fill_n(plane_at(-g), plane, 0.0);
      std::fill_n(plane_at(n - 1 + g), plane, 0.0);
    }
    return;
  }
  if (d.south == MPI_PROC_NULL && d.north == MPI_PROC_NULL) return;
  const int count = int(ng * plane);
  std::vector<double> from_north(static_cast<std::size_t>(count)), from_south(static_cast<std::size_t>(count));
  MPI_Request req[4];
  // The neighbour's ghosts next to this rank: the north's low ghosts are this rank's top planes.
  MPI_Irecv(from_north.data(), count, MPI_DOUBLE, d.north, 31, d.comm, &req[0]);
  MPI_Irecv(from_south.data(), count, MPI_DOUBLE, d.south, 41, d.comm, &req[1]);
  MPI_Isend(plane_at(-ng), count, MPI_DOUBLE, d.south, 31, d.comm, &req[2]);
  MPI_Isend(plane_at(n), count, MPI_DOUBLE, d.north, 41, d.comm, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
  if (d.south != MPI_PROC_NULL) std::fill_n(plane_at(-ng), std::size_t(count), 0.0);
  if (d.north != MPI_PROC_NULL) std::fill_n(plane_at(n), std::size_t(count), 0.0);
  if (d.north != MPI_PROC_NULL)
    for (int g = 0; g < ng; ++g) add_into(plane_at(n - ng + g), from_north.data() + std::size_t(g) * plane);
  if (d.south != MPI_PROC_NULL)
    for (int g = 0; g < ng; ++g) add_into(plane_at(g), from_south.data() + std::size_t(g) * plane);
}

void reverse_sum_x(const Decomp& d, Field& f) {
  const int ng = f.ng, n = f.nx;
  const int jlo = -ng, jhi = f.ny + ng;
  if (d.px == 1 && d.periodic_x) {
    for (int k = -ng; k < f.nz + ng; ++k)
      for (int j = jlo; j < jhi; ++j) {
        double* row = &f(0, j, k);
        for (int g = 1; g <= ng; ++g) {
          row[((-g) % n + n) % n] += row[-g];
          row[(n - 1 + g) % n] += row[n - 1 + g];
          row[-g] = row[n - 1 + g] = 0.0;
        }
      }
    return;
  }
  if (d.west == MPI_PROC_NULL && d.east == MPI_PROC_NULL) return;
  const std::size_t slab = std::size_t(ng) * (jhi - jlo) * (f.nz + 2 * ng);
  std::vector<double> send_lo(slab), send_hi(slab), recv_lo(slab), recv_hi(slab);
  auto pack = [&](double* b, int m0) {
    for (int k = -ng; k < f.nz + ng; ++k)
      for (int j = jlo; j < jhi; ++j) {
        double* row = &f(m0, j, k);
        for (int m = 0; m < ng; ++m) {
          *b++ = row[m];
          row[m] = 0.0;
        }
      }
  };
  auto add = [&](const double* b, int m0) {
    for (int k = -ng; k < f.nz + ng; ++k)
      for (int j = jlo; j < jhi; ++j) {
        double* row = &f(m0, j, k);
        for (int m = 0; m < ng; ++m) row[m] += *b++;
      }
  };
  // Ghosts on a physical face (no neighbour) stay: only the sent ones are zeroed.
  if (d.west != MPI_PROC_NULL) pack(send_lo.data(), -ng);
  if (d.east != MPI_PROC_NULL) pack(send_hi.data(), n);
  MPI_Request req[4];
  MPI_Irecv(recv_hi.data(), int(slab), MPI_DOUBLE, d.east, 30, d.comm, &req[0]);
  MPI_Irecv(recv_lo.data(), int(slab), MPI_DOUBLE, d.west, 40, d.comm, &req[1]);
  MPI_Isend(send_lo.data(), int(slab), MPI_DOUBLE, d.west, 30, d.comm, &req[2]);
  MPI_Isend(send_hi.data(), int(slab), MPI_DOUBLE, d.east, 40, d.comm, &req[3]);
  MPI_Waitall(4, req, MPI_STATUSES_IGNORE);
  if (d.east != MPI_PROC_NULL) add(recv_hi.data(), n - ng);
  if (d.west != MPI_PROC_NULL) add(recv_lo.data(), 0);
}

}  // namespace

void reverse_halo_sum(const Decomp& d, Field& f) {
  reverse_sum_z(d, f);
  reverse_sum_x(d, f);
}

double global_sum(const Decomp& d, double v) {
  double r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, d.comm);
  return r;
}
double global_max(const Decomp& d, double v) {
  double r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, d.comm);
  return r;
}
double global_min(const Decomp& d, double v) {
  double r = 0;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, d.comm);
  return r;
}

}  // namespace turbid
