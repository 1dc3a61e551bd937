// topo-showers: a geometric TOY of gamma-ray showers seen by two telescopes (see
// sim/chain/include/topo/showers.hpp), written as topo-filter events for topo-derive.
#include <boost/program_options.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "topo/cli.hpp"
#include "topo/showers.hpp"

namespace po = boost::program_options;
namespace cli = topo::cli;
using cli::UsageError;
using topo::showers::ToyConfig;

namespace {

const char* usage =
    "topo-showers: a geometric TOY of gamma-ray showers (not the MAGIC Monte Carlo), written as\n"
    "topo-filter events ('<id> <Az> <MAGIC-I cells> <MAGIC-II cells>') for topo-derive.\n\n"
    "Usage: topo-showers --events N --seed S --out FILE [options]\n\n"
    "Each shower: pointing Zd (uniform in cos Zd) and Az, the source --wobble from the camera\n"
    "centre in a random direction, the core uniform within --max-impact of the array centre,\n"
    "the height of the maximum normal; each telescope triggers inside the light pool, and\n"
    "outside with a probability falling exponentially with its distance to the axis; the\n"
    "trigger point in each camera is the shower maximum seen from that telescope (the parallax),\n"
    "moved by a normal offset along and across the image axis; every macrocell whose trigger\n"
    "region (a hexagon of --cell-size around its centre on the lattice of geometry.txt, spaced\n"
    "--cell-pitch) holds the point fires. The camera frame turns with the alt-az mount. Events\n"
    "with a macrocell in both cameras are written, until N; the defaults are docs/table-study.md's.\n"
    "The counts (showers drawn, events, one macrocell in each camera) go to stderr.\n\nOptions";

struct Options {
  std::int64_t events = 0;
  std::string seed_text, out, telescopes, tables_dir;
  std::uint64_t seed = 0;
  ToyConfig toy;
};

void add_physics(po::options_description& d, ToyConfig& t) {
  d.add_options()
      ("zd-min", po::value(&t.zd_min_deg)->default_value(t.zd_min_deg),
       "deg; lowest zenith angle simulated for the paper's tables (Sec. 3)")
      ("zd-max", po::value(&t.zd_max_deg)->default_value(t.zd_max_deg), "deg; highest (Sec. 3)")
      ("az-min", po::value(&t.az_min_deg)->default_value(t.az_min_deg), "deg; Az range 0-360 (Sec. 3)")
      ("az-max", po::value(&t.az_max_deg)->default_value(t.az_max_deg), "deg")
      ("wobble", po::value(&t.wobble_deg)->default_value(t.wobble_deg),
       "deg; source offset from the camera centre, the MAGIC standard (Sec. 3)")
      ("max-impact", po::value(&t.max_impact_m)->default_value(t.max_impact_m),
       "m; impact radius: no shower of these energies triggers beyond it (Sec. 3)")
      ("hmax-mean", po::value(&t.hmax_mean_m)->default_value(t.hmax_mean_m),
       "m above the telescopes; the shower maximum the paper assumes (Sec. 3.1)")
      ("hmax-sigma", po::value(&t.hmax_sigma_m)->default_value(t.hmax_sigma_m),
       "m; spread of the maximum over the energies that trigger (toy guess: ~1 radiation "
       "length of depth)")
      ("pool-radius", po::value(&t.pool_radius_m)->default_value(t.pool_radius_m),
       "m; Cherenkov light-pool radius of a gamma shower at 2.2 km a.s.l., inside which a "
       "telescope always triggers")
      ("pool-falloff", po::value(&t.pool_falloff_m)->default_value(t.pool_falloff_m),
       "m; e-folding of the trigger probability beyond the pool (only bright showers trigger "
       "there; toy guess)")
      ("image-length", po::value(&t.image_length_deg)->default_value(t.image_length_deg),
       "deg; r.m.s. of the trigger point along the image axis (Hillas length of ~100 GeV "
       "images; toy guess)")
      ("image-width", po::value(&t.image_width_deg)->default_value(t.image_width_deg),
       "deg; r.m.s. across the image axis (Hillas width; toy guess)")
      ("cell-pitch", po::value(&t.cell_pitch_deg)->default_value(t.cell_pitch_deg),
       "deg; distance of neighbouring macrocell centres; unknown for the current cameras (the "
       "old MAGIC-I camera: 0.346): the best of docs/table-study.md's scan")
      ("cell-size", po::value(&t.cell_size_deg)->default_value(t.cell_size_deg),
       "deg; a macrocell's trigger region, centre to corner: 3 pixels, the 36-pixel hexagon's "
       "outer pixel centres (paper Sec. 2.1)")
      ("rotation", po::value(&t.rotation_deg)->default_value(t.rotation_deg),
       "deg; orientation of the cells on the sky: direction of macrocell 1 from the centre, "
       "counter-clockwise from camera x (increasing Az); unknown: docs/table-study.md's best")
      ("mirror", po::value(&t.mirror)->default_value(t.mirror)->implicit_value(true),
       "with --rotation, the orientation: false = macrocells 1, 2, 3, ... clockwise on the "
       "camera (y up), true = counter-clockwise; unknown: docs/table-study.md's best");
}

po::options_description describe(Options& o) {
  po::options_description d(usage);
  d.add_options()("help,h", "show this help")
      ("events", po::value(&o.events), "stereo events to write (required), 1 to 10^8")
      ("seed", po::value(&o.seed_text), "random seed (required), digits only")
      ("out", po::value(&o.out), "the event file to write (required)")
      ("telescopes", po::value(&o.telescopes)->value_name("FILE"),
       "telescope positions, two lines '<name> <x> <y> <z>' in m, x north, y west (default: "
       "MAGIC-I and MAGIC-II from ctapipe_io_magic)")
      ("tables", po::value(&o.tables_dir)->value_name("DIR"),
       "geometry.txt of the macrocells (default: the project's tables/)");
  add_physics(d, o.toy);
  return d;
}

Options parse(int argc, char** argv, bool& help) {
  Options o;
  const po::options_description d = describe(o);
  po::variables_map vm;
  help = cli::store_or_usage_error(argc, argv, d, nullptr, vm);
  if (help) {
    std::cout << d << "\n";
    return o;
  }
  for (const char* required : {"events", "seed", "out"})
    if (!vm.count(required)) throw UsageError(std::string("--") + required + " is required");
  if (o.events < 1 || o.events > 100'000'000) throw UsageError("--events must be 1 to 10^8");
  o.seed = cli::parse_seed(o.seed_text, "--seed");
  cli::check_outputs({{"--out", o.out}});
  try {
    topo::showers::check(o.toy);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return o;
}

std::string cell_list(topo::chain::Mask mask) {
  std::string list;
  for (int i = 0; i < topo::n_macrocells; ++i)
    if (mask >> i & 1u) list += (list.empty() ? "" : ",") + std::to_string(i);
  return list;
}

std::string header(const Options& o, int argc, char** argv) {
  std::ostringstream h;
  h << "# topo-showers: a geometric TOY of gamma-ray showers, not the MAGIC Monte Carlo.\n#";
  for (int i = 0; i < argc; ++i) h << " " << argv[i];
  h << "\n# telescopes:";
  for (const auto& t : o.toy.telescopes) h << " " << t.name << " (" << t.x << ", " << t.y << ", " << t.z << ") m";
  h << "\n# <id> <pointing Az, deg> <MAGIC-I macrocells> <MAGIC-II macrocells>\n";
  return h.str();
}

int run(Options o, int argc, char** argv) {
  if (!o.telescopes.empty()) o.toy.telescopes = topo::showers::read_telescopes(o.telescopes);
  const topo::Geometry geometry = topo::load_geometry(
      o.tables_dir.empty() ? topo::TableFiles::project_defaults().geometry
                           : topo::TableFiles::in_dir(o.tables_dir).geometry);
  std::string text = header(o, argc, argv);
  std::int64_t id = 0;
  char line[96];
  const auto counts = topo::showers::simulate(
      o.toy, geometry, o.events, o.seed, [&](const topo::showers::ToyEvent& e) {
        std::snprintf(line, sizeof line, "%lld %.3f %s %s\n", static_cast<long long>(id++),
                      e.az_deg, cell_list(e.m1).c_str(), cell_list(e.m2).c_str());
        text += line;
      });
  cli::write_file_atomically(o.out, text);
  std::cerr << "topo-showers: " << counts.showers << " showers drawn, " << counts.triggered
            << " stereo events written to " << o.out << ", " << counts.one_one
            << " with one macrocell in each camera\n";
  return cli::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::guarded_main("topo-showers", argc, argv, parse,
                           [&](const Options& o) { return run(o, argc, argv); });
}
