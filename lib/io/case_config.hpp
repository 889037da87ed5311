#pragma once
// The validated case: every setting of a run, in SI units, with defaults filled in.
// The keys, their ranges and defaults are the schema's (io/case_schema.hpp); read_case() reads
// them.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "eos/eos_table.hpp"
#include "eos/jwl.hpp"
#include "eos/mie_gruneisen.hpp"
#include "eos/polytropic_gas.hpp"
#include "kernel/kernel.hpp"

namespace uwx::bubble {
struct RadialProfile;
}

namespace uwx {

class YamlReader;
}  // namespace uwx
namespace YAML {
class Node;
}  // namespace YAML
namespace uwx {

enum class WallType { none, free_slip, no_slip };
enum class DensityModel { summation, continuity };
enum class ViscosityModel { none, hu_adams, monaghan };
enum class InitialPressure { zero, hydrostatic };
enum class StageKind { bubble, shock };
/// Bubble-stage time integration: the thesis's modified predictor-corrector (2.34-2.35, two
/// force evaluations per step) or position Verlet (drift-kick-drift, one evaluation per step).
enum class TimeScheme { predictor_corrector, position_verlet };
enum class EosType { tait, jwl, mie_gruneisen, polynomial, polytropic };
enum class DetonationMode { programmed, instantaneous };
enum class OrbWeights { neighbours, uniform };
enum class MaterialPhase { liquid, gas };
enum class FillShape { block, circle, sphere };
/// What a circle/sphere fill's own pressure means (docs/input.md "fill"): `equilibrium`, a bubble
/// at rest in balance with the liquid around it (the block's pressure at the centre plus the
/// Laplace jump); `absolute`, the material's reference-state pressure as it stands (an explosion
/// bubble at its maximum radius, P(Rmax) = P0 (R0/Rmax)^(3 kappa), far below the water's).
enum class InnerPressure { equilibrium, absolute };

struct MaterialConfig {
  std::string name;
  MaterialPhase phase = MaterialPhase::liquid;
  double density = 1000.0;           ///< reference density rho0 [kg/m^3]
  double sound_speed = 0.0;          ///< Tait c0 [m/s]; polytropic: sqrt(kappa P_ref / rho0)
  double gamma = 7.0;                ///< Tait exponent (gas default 1.4)
  double background_pressure = 0.0;  ///< constant added to the Tait pressure [Pa]
  double dynamic_viscosity = 0.0;    ///< eta [Pa s]
  /// Bubble-stage liquid: the absolute pressure the EOS pressure is not allowed below (the
  /// cavitation cut-off, eos/cavitation.hpp); -inf: off.
  double cavitation_pressure = -std::numeric_limits<double>::infinity();
  EosType eos = EosType::tait;
  JwlEos jwl;                     ///< eos: jwl (rho0 = density); an explosive of the shock stage
  MieGruneisenEos mie_gruneisen;  ///< eos: mie_gruneisen (rho0 = density)
  PolynomialWaterEos polynomial;  ///< eos: polynomial (rho0 = density)
  PolytropicGasEos polytropic;    ///< eos: polytropic (rho0 = density)

  /// The material's equation of state (eos: tait from density, sound_speed, gamma and
  /// background_pressure; the others as read).
  Eos eos_model() const {
    switch (eos) {
      case EosType::jwl:
        return jwl;
      case EosType::mie_gruneisen:
        return mie_gruneisen;
      case EosType::polynomial:
        return polynomial;
      case EosType::polytropic:
        return polytropic;
      case EosType::tait:
      default:
        return TaitEos{density, sound_speed, gamma, background_pressure};
    }
  }
};

struct FillConfig {
  std::string material;
  int material_index = 0;
  FillShape shape = FillShape::block;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  ///< the block filled on the lattice [m]
  /// circle/sphere: the particles of the earlier entries inside it change to this material
  std::array<double, 3> centre{0, 0, 0};
  double radius = 0.0;
  InitialPressure initial_pressure = InitialPressure::hydrostatic;
  /// circle/sphere: what its material's pressure means
  InnerPressure inner_pressure = InnerPressure::equilibrium;
  /// sphere: the liquid around it starts in the pressure field of a bubble at rest (Rayleigh)
  bool rayleigh_pressure = false;
  /// sphere: the sphere and the liquid around it start in this radial state about the centre
  /// (an explosion's bubble stage from the transition, charge.bubble_start: transition)
  std::shared_ptr<const bubble::RadialProfile> profile;
  int line = 0;  ///< line in the case file, for messages
};

/// A region of `refinement.regions` (adapt/refinement.hpp): particles inside it are refined to
/// `level`, with bands of the coarser levels around it.
struct RefineRegion {
  FillShape shape = FillShape::block;              ///< block (box), circle (2D) or sphere (3D)
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  ///< block [m]
  std::array<double, 3> centre{0, 0, 0};           ///< circle/sphere [m]
  double radius = 0.0;                             ///< circle/sphere [m]
  int level = 1;
  int line = 0;
};

/// `refinement.interface` (adapt/interface_distance.hpp): particles within `width` of the
/// gas-liquid interface are refined to `level`, with bands of the coarser levels around them.
struct RefineInterface {
  bool enabled = false;  ///< a `refinement.interface:` section is present
  int level = 1;
  double width = 0.0;  ///< [m]
};

/// Adaptive particle resolution (bubble stage; docs/input.md "Refinement"): levels of spacing
/// dx / 2^L, a per-particle h following the particle's volume, split and merge.
struct RefinementConfig {
  bool enabled = false;  ///< a `refinement:` section is present
  int max_level = 3;     ///< the deepest level (levels 0 .. max_level)
  std::vector<RefineRegion> regions;
  RefineInterface at_interface;
  /// Split when V_i > split V_target, merge 2^D siblings when each V_k < merge V_target (0: the
  /// defaults 2^(D/2), 2^(-D/2), the geometric middle between two levels).
  double split = 0.0, merge = 0.0;
  double buffer = 1.0;  ///< width of each level's band around a region, in its kernel supports
  long every = 1;       ///< steps between refinement passes
};

/// A pressure gauge (diag/gauges.hpp): a named fixed point, one column of gauges.csv.
struct GaugeConfig {
  std::string name;
  std::array<double, 3> x{0, 0, 0};  ///< [m]
  int line = 0;
};

/// The shock-to-bubble transition (thesis §2.6; lib/bubble/transition.hpp): shock stage, 3D.
struct TransitionConfig {
  bool enabled = false;      ///< a `transition:` section is present
  double depth = 0.0;        ///< charge depth below the free surface [m]
  double tolerance = 0.005;  ///< relative distance to the K1 law that ends the stage
  double k1 = 1.396e5;       ///< K1 [Pa (kg/m^3)^-1.25]
  double symmetry = 1.0;     ///< the domain is 1/symmetry of the charge's surroundings (1, 2, 4, 8)
  int rmax = 3;  ///< 0 mean, 1 rayleigh_plesset, 2 empirical, 3 keller_miksis (bubble::RmaxChoice)
  double water_density = 1000.0;           ///< [kg/m^3] for Rayleigh-Plesset and P_ref
  double water_sound_speed = 1500.0;       ///< c of Keller-Miksis [m/s]
  double atmospheric_pressure = 101325.0;  ///< [Pa]
  double gravity = 9.81;                   ///< [m/s^2] for P_ref = P_atm + rho g D
};

/// The explosion that makes the bubble (lib/stage/charge_cases.hpp): a bubble-stage case with a
/// `charge:` section first runs the charge's shock stage in 1D spherical symmetry until the
/// transition fires, then fills a sphere of the gas material, of the sized radius, at `centre`.
struct ChargeConfig {
  bool enabled = false;
  double mass = 0.0;                      ///< TNT [kg]
  std::array<double, 3> centre{0, 0, 0};  ///< bubble centre in the bubble-stage domain [m]
  std::string gas;                        ///< the gas material the bubble is filled with
  int gas_index = -1;
  /// charge.bubble_start: the bubble stage starts at the sized maximum, at rest (false), or at
  /// the transition t*, from the shock stage's state (true; diag/transition_profile.hpp).
  bool start_at_transition = false;
  /// The shock stage's numerics (charge.shock; stage/charge_cases.cpp builds the case).
  long shock_shells = 40;  ///< shells across the charge radius
  KernelType shock_kernel = KernelType::gaussian;
  double shock_h_over_spacing = 1.2;
  double shock_h_floor = 0.5;
  double shock_radius = 100.0;  ///< the domain's radius in charge radii
  double shock_cfl = 0.25;
  double shock_end = 0.0;  ///< [s]; 0: shock_end_default()
  /// The times of a charge scale as W^(1/3): this factor against the thesis's CASE 1 (60.2 g).
  double time_scale() const { return std::cbrt(mass / 0.0602); }
  /// 2 ms for CASE 1, scaled.
  double shock_end_default() const { return 2.0e-3 * time_scale(); }
  /// tolerance, k1, rmax as given; depth, P_atm, g and the water from the case (io/case_config.cpp)
  TransitionConfig transition;
  int line = 0;  ///< of the charge: key, for messages
};

struct CaseConfig {
  std::string source;  ///< case file path
  std::string name;
  int dimension = 2;
  StageKind stage = StageKind::bubble;  ///< which solver runs the case
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<WallType, 6> walls{};  ///< x_lo, x_hi, y_lo, y_hi, z_lo, z_hi
  /// 1D shock stage: slab, cylinder or sphere about x = 0 (core/geometry.hpp).
  Geometry geometry = Geometry::planar;

  double spacing = 0.01;  ///< initial particle spacing dx [m]
  KernelType kernel = KernelType::gaussian;
  double h_over_spacing = 1.2;
  /// Shock stage: the variable h never falls below h_floor * h0 (0: no floor). For 1D spheres,
  /// whose water shells thin as 1/r^2 around the expanding products (docs/theory.md).
  double h_floor = 0.0;

  std::vector<MaterialConfig> materials;
  std::vector<FillConfig> fill;

  std::array<double, 3> gravity{0, 0, 0};
  DensityModel density = DensityModel::continuity;
  ViscosityModel viscosity = ViscosityModel::monaghan;
  double av_alpha = 0.05, av_beta = 0.0;  ///< Monaghan (2.26-2.28)
  double av_epsilon = 0.01;               ///< eps in the r^2 + (eps h)^2 denominators (2.28, 2.29)
  /// Subtracted from every pressure in the momentum equation (not in the EOS): with a constant
  /// ambient pressure in the water EOS this keeps a free surface at rest (docs/theory.md
  /// "Background pressure in the momentum equation").
  double momentum_reference_pressure = 0.0;
  double interface_sharpness = 0.08;  ///< coefficient of the interface force (2.33)
  double surface_tension = 0.0;       ///< sigma [N/m] (Adami et al. 2010); 0: off

  /// Shock stage: how the explosive (materials with eos: jwl) turns into detonation products.
  DetonationMode detonation = DetonationMode::programmed;
  std::array<double, 3> detonation_point{0, 0, 0};  ///< initiation point of the programmed burn
  double burn_width = 1.5;       ///< programmed-burn ramp width in particle spacings (F1)
  bool compression_burn = true;  ///< also burn on compression, F2 = (1 - V)/(1 - V_CJ)

  double t_end = 1.0;
  double cfl = 0.25;              ///< acoustic: C h/(c+|u|max)
  double force_factor = 0.25;     ///< force: F sqrt(h/|a|max)
  double viscous_factor = 0.125;  ///< viscous: V rho h^2/eta (2.36)
  long max_steps = 0;             ///< 0: unlimited
  long reorder_every = 20;        ///< steps between cache reorderings of the particles
  TimeScheme scheme = TimeScheme::predictor_corrector;  ///< bubble stage only
  bool stop_at_rebound = false;  ///< time.stop_at: rebound (the second bubble-volume maximum)

  OrbWeights orb_weights = OrbWeights::neighbours;  ///< what a particle weighs in the ORB cut
  double rebalance_threshold = 1.1;  ///< re-cut the ORB boxes when max/mean load exceeds it
  long rebalance_every = 20;         ///< steps between load checks

  double output_interval = 0.1;
  double diagnostics_interval = 0.01;
  bool dam_front = false;   ///< write front.csv (dam-break surge front and column height)
  bool energy_csv = false;  ///< write energy.csv (shock stage, on by default) / bubble_energy.csv
  std::vector<GaugeConfig> gauges;  ///< pressure gauges, written to gauges.csv (none: no file)
  TransitionConfig transition;
  RefinementConfig refinement;
  ChargeConfig charge;  ///< bubble stage: the charge whose shock stage sizes the bubble
  bool bubble = false;  ///< write bubble.csv (gas volume, centroid, circularity; default: gas)
  /// Mirror walls that are symmetry planes of the bubble (face indices as in `walls`):
  /// bubble.csv describes the whole, mirrored bubble.
  std::vector<int> bubble_symmetry;
  bool jet = false;          ///< write jet.csv (the bubble on the symmetry planes' axis)
  int bubble_material = -1;  ///< the material bubble.csv and jet.csv follow (-1: every gas)
  double progress_seconds = 3.0;

  long checkpoint_every_steps = 0;     ///< write a checkpoint every this many steps (0: off)
  double checkpoint_every_time = 0;    ///< ... or every this much simulated time [s] (0: off)
  double checkpoint_wall_seconds = 0;  ///< ... or this long after the last one (0: off)
  long checkpoint_keep = 2;            ///< newest checkpoints kept in the output folder

  /// The resolved case as YAML (config.resolved.yaml without its comment line); checkpoints store
  /// it, and a restart compares it with the case (restart_difference).
  std::string resolved_yaml;

  double h() const { return h_over_spacing * spacing; }
  /// More than one phase (a liquid and a gas): the interface terms are on.
  bool multiphase() const;
  bool has_gas() const;
  double support_radius() const { return kernel_support(kernel) * h(); }
};

/// Read and validate a case; throws ConfigError naming the key and line. The reader's tree is
/// left holding the resolved configuration (defaults filled in).
CaseConfig read_case(YamlReader& reader);

/// Number of lattice particles a fill block yields (for --check and allocation); 0 for a sphere
/// fill (its particles are counted in the blocks it lies in).
std::size_t count_fill_particles(const CaseConfig& cfg, const FillConfig& f);

/// Warnings about the initial state (empty: none): liquid blocks that meet with a jump in their
/// hydrostatic pressures, each p_b + rho g.(x - x_top) from its own top (a soft layer above
/// the water needs background_pressure = P_atm - rho g thickness to meet it at P_atm).
std::vector<std::string> fill_warnings(const CaseConfig& cfg);

std::string to_string(WallType w);

/// Where a resolved case `now` differs from the resolved case `then` (YAML text, e.g. a
/// checkpoint's), ignoring the keys that a restart may change: time.end, time.max_steps, output.*
/// and checkpoint.*. Returns "" when they agree, else the first differing key path and both values,
/// e.g. "time.cfl (0.25 then, 0.3 now)". Numbers compare by value, so 0.250 equals 0.25; the order
/// of the materials matters (it is their index). Throws ConfigError if `then` is not YAML.
std::string restart_difference(const std::string& then, const YAML::Node& now);

}  // namespace uwx
