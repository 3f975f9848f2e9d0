// DEM speed benchmark driver: runs a DEM-only case (default bench/dem_settle/case.toml) through
// run_dem_case and prints particle-steps per second and memory per particle from summary.json.
//   bench_dem_settle [CASE] [key=value ...]      (mpiexec -n 2 for the 2-rank figure)
#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "core/config_reader.hpp"
#include "core/fp_mode.hpp"
#include "particles/dem_run.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  turbid::flush_subnormals_to_zero();  // as turbid does (core/fp_mode.hpp)
  int rank = 0, size = 1, rc = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  try {
    turbid::RunOptions o;
    o.case_path = argc > 1 && std::string(argv[1]).find('=') == std::string::npos ? argv[1]
                                                                                   : TURBID_SOURCE_DIR "/bench/dem_settle/case.toml";
    auto doc = turbid::parse_case_file(o.case_path);
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]).find('=') != std::string::npos) turbid::apply_override(doc, argv[i]);
    o.output_dir = "runs/bench_dem_settle_np" + std::to_string(size);
    o.overwrite = true;
    rc = turbid::run_dem_case(doc, o, MPI_COMM_WORLD);
    if (rank == 0) {
      std::ifstream f(o.output_dir + "/summary.json");
      std::stringstream s;
      s << f.rdbuf();
      std::printf("%s\n", s.str().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    rc = 2;
  }
  MPI_Finalize();
  return rc;
}
