// libFuzzer target (manual, `scripts/fuzz --raw-hdf5`; not run in CI): raw bytes as a checkpoint
// file, read the way `uwx --restart FILE` reads it
// (app/uwx.cpp check_restart, stage/simulation.cpp resume_run): read_checkpoint_meta, the recorded
// case against a case (restart_difference), the XDMF series, then read_checkpoint<D> of the
// file's dimension. The bytes go to a file in a private temporary folder; MPI_COMM_SELF. A
// damaged file must end in a CheckpointError (or the ConfigError of restart_difference); any other
// exception, a crash, a sanitizer report or a hang is a finding. Most of what it finds is in
// HDF5 1.10.8's parser of corrupt files, not in uwx (README.md, known/fuzz_checkpoint_bytes/);
// CI fuzzes the reader's logic on well-formed files instead (fuzz_checkpoint_content).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fuzz_common.hpp"
#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/xdmf.hpp"

namespace {

std::string file_path;
YAML::Node a_case;  // what the checkpoint's case is compared with

void write_file(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(file_path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(file_path.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  uwx::fuzz::init_mpi(argc, argv);
  file_path = uwx::fuzz::temp_dir() + "/checkpoint_000000001.h5";
  a_case = YAML::Load(uwx::fuzz::kRestartCase);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  write_file(data, size);
  try {
    const uwx::CheckpointMeta meta = uwx::read_checkpoint_meta(file_path, MPI_COMM_SELF);
    (void)uwx::restart_difference(meta.config_yaml, a_case);
    try {
      (void)uwx::decode_xdmf_steps(meta.xdmf_series);
    } catch (const std::invalid_argument&) {  // resume_run makes it a CheckpointError
    }
    if (meta.dimension == 1)
      (void)uwx::read_checkpoint<1>(file_path, MPI_COMM_SELF);
    else if (meta.dimension == 2)
      (void)uwx::read_checkpoint<2>(file_path, MPI_COMM_SELF);
    else if (meta.dimension == 3)
      (void)uwx::read_checkpoint<3>(file_path, MPI_COMM_SELF);
  } catch (const uwx::ConfigError&) {  // CheckpointError included
  }
  return 0;
}
