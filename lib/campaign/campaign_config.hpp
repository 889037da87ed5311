#pragma once
// A campaign file: a base case and the parameters that vary across its runs, with how the runs
// are launched on this machine (`--local`) and on Slurm. docs/campaigns.md lists the keys.
//   campaign: charge_depth
//   base: ../tnt55g_ci.yaml           # relative to the campaign file
//   combine: product                  # or zip
//   parameters:
//     charge.mass: [0.010, 0.035, 0.055]
//     time.cfl: {from: 0.2, to: 0.4, count: 3}
//   zip: [[charge.centre, domain.hi]]   # vary together inside a product
//   ranks: 2
//   slurm: {time: "00:30:00", partition: batch, signal_seconds: 120}
#include <string>
#include <vector>

namespace uwx::campaign {

/// One parameter: a key path of the case (as `--set` spells it) and its values, each as YAML
/// text (a number, a list, a name).
struct Parameter {
  std::string key;
  std::vector<std::string> values;
  int line = 0;  ///< of its key in the campaign file
};

enum class Combine { product, zip };
/// How a run's ranks are started: mpirun -np N, srun -n N (inside a Slurm allocation), or the
/// executable itself (one rank).
enum class Launcher { mpirun, srun, direct };

const char* to_string(Launcher l);

struct SlurmSettings {
  std::string time = "01:00:00";  ///< one job's limit, as sbatch --time takes it
  long time_seconds = 3600;       ///< the same in seconds
  std::string partition, account;
  long signal_seconds = 300;  ///< SIGUSR1 this long before the limit
  long max_restarts = 50;     ///< segments of one run's chain before it is left failed
  long max_parallel = 0;      ///< array tasks at once (0: as many as Slurm gives)
  Launcher launcher = Launcher::srun;
  std::vector<std::string> sbatch_lines;  ///< further "#SBATCH ..." options, e.g. "--mem=4G"
};

struct LocalSettings {
  Launcher launcher = Launcher::direct;  ///< direct for one rank, else mpirun (resolved)
  std::vector<std::string> mpirun_args;  ///< e.g. --oversubscribe
};

struct CampaignConfig {
  std::string name;
  std::string file;       ///< the campaign file as given
  std::string base;       ///< the base case, resolved against the campaign file's folder
  std::string base_text;  ///< the base case's bytes, as read
  Combine combine = Combine::product;
  std::vector<Parameter> parameters;
  std::vector<std::vector<std::string>> zip;  ///< groups of parameter keys
  long ranks = 1;
  LocalSettings local;
  SlurmSettings slurm;
  std::string text;  ///< the campaign file's bytes
};

/// Read and check a campaign file: errors are ConfigErrors naming the file, line and key.
CampaignConfig read_campaign(const std::string& path);

/// Whether `s` may stand as a partition or account name in a job script.
bool slurm_word(const std::string& s);

/// "HH:MM:SS", "MM", "D-HH:MM:SS" ... (sbatch's forms) in seconds; -1 if not one of them.
long slurm_time_seconds(const std::string& text);

}  // namespace uwx::campaign
