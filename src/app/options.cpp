#include "app/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <utility>

#include "core/error.h"

namespace vsl {

namespace {

long long parse_int(const std::string& flag, const std::string& v, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE)
    fail(flag, ": expected an integer, got '", v, "'");
  if (x < lo || x > hi) fail(flag, ": ", v, " is out of range [", lo, ", ", hi, "]");
  return x;
}

double parse_double(const std::string& flag, const std::string& v, double lo, double hi) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    fail(flag, ": expected a finite number, got '", v, "'");
  if (x < lo || x > hi) fail(flag, ": ", v, " is out of range [", lo, ", ", hi, "]");
  return x;
}

float parse_float(const std::string& flag, const std::string& v, double lo, double hi) {
  return float(parse_double(flag, v, lo, hi));
}

// --fail-above METRIC=VALUE: a known metric name and a finite number.
std::pair<std::string, double> parse_fail_above(const std::string& v) {
  const auto eq = v.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
    fail("--fail-above: expected METRIC=VALUE (e.g. relmse=0.01), got '", v, "'");
  const std::string name = v.substr(0, eq);
  std::string known;
  bool found = false;
  for (const std::string& n : metric_names()) {
    known += (known.empty() ? "" : ", ") + n;
    found |= n == name;
  }
  if (!found) fail("--fail-above: unknown metric '", name, "' (", known, ")");
  return {name, parse_double("--fail-above " + name, v.substr(eq + 1), -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::max())};
}

bool parse_switch(const std::string& flag, const std::string& v) {
  if (v == "on") return true;
  if (v == "off") return false;
  fail(flag, ": expected on or off, got '", v, "'");
}

void parse_res(const std::string& v, int& w, int& h) {
  const auto x = v.find('x');
  if (x == std::string::npos) fail("--res: expected WxH (e.g. 512x512), got '", v, "'");
  w = int(parse_int("--res", v.substr(0, x), 1, 65536));
  h = int(parse_int("--res", v.substr(x + 1), 1, 65536));
}

Method parse_method(const std::string& v) {
  if (v == "vsl") return Method::Vsl;
  if (v == "vpl") return Method::Vpl;
  if (v == "vpl-clamped") return Method::VplClamped;
  if (v == "direct") return Method::Direct;
  if (v == "pt") return Method::Pt;
  if (v == "vsl-progressive") return Method::VslProgressive;
  fail("--method: unknown method '", v, "' (vsl, vsl-progressive, vpl, vpl-clamped, direct, pt)");
}

std::string stem(const std::string& scene) {
  std::filesystem::path p(scene);
  return p.stem().string().empty() ? "vsl" : p.stem().string();
}

std::array<float, 3> parse_rgb(const std::string& flag, const std::string& v) {
  std::array<float, 3> out{};
  std::size_t n = 0, start = 0;
  while (start <= v.size()) {
    const std::size_t comma = std::min(v.find(',', start), v.size());
    if (n == 3) fail(flag, ": expected R,G,B (three numbers), got '", v, "'");
    out[n++] = parse_float(flag, v.substr(start, comma - start), 0.0, 1e30);
    start = comma + 1;
  }
  if (n != 3) fail(flag, ": expected R,G,B (three numbers), got '", v, "'");
  return out;
}

std::array<float, 9> parse_look_at(const std::string& v) {
  std::array<float, 9> out{0, 0, 0, 0, 0, 0, 0, 1, 0};
  std::size_t n = 0, start = 0;
  while (start <= v.size()) {
    const std::size_t comma = std::min(v.find(',', start), v.size());
    if (n == 9) fail("--look-at: expected 6 or 9 comma-separated numbers, got '", v, "'");
    out[n++] = parse_float("--look-at", v.substr(start, comma - start), -1e30, 1e30);
    start = comma + 1;
  }
  if (n != 6 && n != 9) fail("--look-at: expected 6 or 9 comma-separated numbers (eye, target[, up]), got '", v, "'");
  return out;
}

// --crop X0,X1,Y0,Y1: fractions of the image, pbrt's --cropwindow order.
void parse_crop(const std::string& v, double crop[4]) {
  std::size_t n = 0, start = 0;
  while (start <= v.size()) {
    const std::size_t comma = std::min(v.find(',', start), v.size());
    if (n == 4) break;
    crop[n++] = parse_double("--crop", v.substr(start, comma - start), 0.0, 1.0);
    start = comma + 1;
  }
  if (n != 4 || start <= v.size()) fail("--crop: expected X0,X1,Y0,Y1 (fractions of the image), got '", v, "'");
  if (crop[0] >= crop[1] || crop[2] >= crop[3]) fail("--crop ", v, ": needs X0 < X1 and Y0 < Y1");
}

// --passes A:B: passes A to B - 1.
void parse_passes(const std::string& v, int& first, int& end) {
  const std::size_t colon = v.find(':');
  if (colon == std::string::npos) fail("--passes: expected A:B (passes A to B - 1 of --spp), got '", v, "'");
  first = int(parse_int("--passes", v.substr(0, colon), 0, 1 << 20));
  end = int(parse_int("--passes", v.substr(colon + 1), 1, 1 << 20));
  if (first >= end) fail("--passes ", v, ": needs A < B");
}

ColumnsPass parse_columns_pass(const std::string& v) {
  if (v == "compute") return ColumnsPass::Compute;
  if (v == "raster") return ColumnsPass::Raster;
  fail("--columns-pass: expected compute or raster, got '", v, "'");
}

RowsDevice parse_rows_device(const std::string& v) {
  if (v == "host") return RowsDevice::Host;
  if (v == "gpu") return RowsDevice::Gpu;
  fail("--rows-on: expected host or gpu, got '", v, "'");
}

}  // namespace

std::string usage(const std::string& command) {
  if (command == "render")
    return
        "usage: vsl render [SCENE] [options]\n"
        "  Renders SCENE (a built-in name or a .gltf/.glb path; default cornell-glossy)\n"
        "  headless with the chosen method (VSLs by default), and writes a linear EXR\n"
        "  and a PNG.\n"
        "\n"
        "  -o FILE              EXR output (default: <scene>.exr)\n"
        "  --png FILE           PNG output (default: the EXR path with .png)\n"
        "  --res WxH            image size in pixels (default 512x512)\n"
        "  --method M           vsl (default), vsl-progressive (passes of vsl whose\n"
        "                       radii shrink: converges to the unbiased image),\n"
        "                       vpl (glossy emission, no clamp), vpl-clamped\n"
        "                       (diffuse emission and --clamp), direct,\n"
        "                       pt (the CPU reference path tracer)\n"
        "  --lights N           virtual lights to trace (default 10000)\n"
        "  --rows R             MRCS rows: sampled pixels (default 300)\n"
        "  --cols C             MRCS columns: representative lights; 0 = all (default 300)\n"
        "  --rows-on host|gpu   MRCS rows by ray-traced visibility on the CPU (default)\n"
        "                       or by a cube shadow map per row on the GPU\n"
        "  --columns-pass compute|raster\n"
        "                       column shading as a compute pass or as a full-screen\n"
        "                       fragment pass per batch, blended (default raster;\n"
        "                       compute where the device cannot blend RGBA32F)\n"
        "  --radius-k K         VSL radius from the K-th nearest light (default 10)\n"
        "  --radius-scale S     VSL radius = S * that distance (default 2)\n"
        "  --radius-alpha A     vsl-progressive: radius reduction, r_i^2 = r_(i-1)^2\n"
        "                       (i + A) / (i + 1); 1 keeps the radius (default 2/3)\n"
        "  --vsl-samples M      multiplier of the VSL sample count (default 1)\n"
        "  --vsl-crease on|off  the authors' crease normalisation of the VSL (default on)\n"
        "  --clamp X            vpl-clamped: largest RGB contribution per light (default 0.01)\n"
        "  --indirect-only      leave out the direct light (bounce-0 lights)\n"
        "  --max-depth D        longest light path, in scattering events: 1 = direct\n"
        "                       light only (pbrt's maxdepth; default 32, every method)\n"
        "  --spp N              jittered samples per pixel (default 1; pt and\n"
        "                       vsl-progressive: passes, one sample each)\n"
        "  --time-limit T       pt, vsl-progressive: stop after T seconds (at a whole pass)\n"
        "  --checkpoint K       pt, vsl-progressive: write the outputs every K passes\n"
        "  --budget T           choose the method and its settings for the lowest\n"
        "                       expected error in T seconds on this machine, and\n"
        "                       end within them (prints the choice; --stats: budget)\n"
        "  --seed S             random seed (default 1)\n"
        "  --pixel-centres      every sample at its pixel's centre, no jitter (to compare\n"
        "                       with centre-sampled references pixel for pixel)\n"
        "  --crop X0,X1,Y0,Y1   render only this window, in fractions of the image (pbrt's\n"
        "                       --cropwindow): an EXR whose data window is the tile; the\n"
        "                       lights, rows and clusters are the whole image's, so tiles\n"
        "                       join (vsl merge) into exactly the whole render\n"
        "  --passes A:B         pt, vsl-progressive: passes A to B - 1 of the --spp-pass\n"
        "                       run, their mean (vsl merge averages ranges into the run)\n"
        "  --area-samples M     direct: point samples over the area lights (default 64)\n"
        "  --shadow-res P       shadow-map resolution (default 512 direct, 256 virtual lights)\n"
        "  --shadow-cull on|off draw only the triangle clusters each shadow view sees (default on)\n"
        "  --light-cull on|off  columns: shade only the lights each 8x8 pixel tile may\n"
        "                       receive (facing tests on the tile's bounds), the VSL's\n"
        "                       cone-only ones by a leaner loop (default on)\n"
        "  --shadow-simplify E  simplify the shadow geometry to error E, a fraction of the\n"
        "                       scene's size; 0 = the full geometry (default 1e-4)\n"
        "  --exposure EV        PNG exposure in stops (default 0)\n"
        "  --look-at E,T[,U]    camera at E looking at T (x,y,z each), up U (default +Y)\n"
        "  --fov DEG            vertical field of view (default: the scene camera's)\n"
        "  --env FILE           environment light: an equirectangular .exr or .hdr, +Y up\n"
        "  --env-rotate DEG     turn the environment about +Y (counter-clockwise from above)\n"
        "  --sky R,G,B          a uniform sky of that radiance (a scene with no light gets 1,1,1)\n"
        "  --env-samples M      direct/many-light: directions sampled from the environment (default 256)\n"
        "  --subdivide N        split the non-emissive triangles until the scene has N\n"
        "                       (same surfaces, more triangles: for measuring scale)\n"
        "  --stats FILE         write stage times and counts as JSON\n"
        "  --device NAME|INDEX  Vulkan device (see 'vsl devices'; default: the best GPU)\n"
        "  --validate           enable the Khronos validation layer; fail on any message\n"
        "  --check              count NaN/Inf after each stage; exit 5 if any (stats: \"check\")\n"
        "  --quiet              no progress on stderr\n"
        "  -h, --help           this help\n";
  if (command == "view")
    return
        "usage: vsl view [SCENE] [render options] [view options]\n"
        "  Opens a window on SCENE and refines it while the camera rests: every\n"
        "  frame adds one independent render (a new light set and clustering) to\n"
        "  the mean; a moving camera shows a cheap preview instead. Takes the\n"
        "  render options but those of a render to files (-o, --png, --spp,\n"
        "  --time-limit, --checkpoint, --crop, --passes, --check); --res is the\n"
        "  window size (default 1280x720), and --rows/--cols default to 100/32 per\n"
        "  frame.\n"
        "\n"
        "  mouse: left drag orbits, right or middle drag pans, wheel zooms\n"
        "  keys:  W A S D Q E fly, R resets the camera, C prints it as render flags,\n"
        "         F12 saves a screenshot, F5 reloads the scene, Esc closes\n"
        "\n"
        "  --frames N           run N frames, then exit (default: until closed)\n"
        "  --screenshot FILE    write the accumulated image on exit (.exr, plus .png)\n"
        "  --camera-path FILE   play one action per frame: orbit DX DY (degrees),\n"
        "                       pan DX DY, zoom STEPS, fly X Y Z, reset, resize W H, rest,\n"
        "                       print (the view as a vsl render command)\n"
        "  --window-shot FILE   with --frames: PNG of the last frame's window, panel included\n"
        "  --stats FILE         frames, batches, preview and batch times, convergence as JSON\n";
  if (command == "bench")
    return
        "usage: vsl bench [options]\n"
        "  Benchmarks the renderer's stages with Google Benchmark: GPU cases report\n"
        "  manual time from timestamp queries; a calibration kernel (288 FLOP and one\n"
        "  shadow lookup per sample) runs first, and shading cases report\n"
        "  ratio_to_calibration = ns_per_sample / its ns per sample.\n"
        "\n"
        "  --quick              the short CI set (under 60 s on 2 cores)\n"
        "  --json FILE          Google Benchmark JSON (for tools/bench_compare.py)\n"
        "  --filter REGEX       only the cases whose names match\n"
        "  --repetitions N      repeat each case N times; adds mean/median/stddev\n"
        "  --list               print the case names\n"
        "  --device NAME|INDEX  Vulkan device\n"
        "  --validate           enable the Khronos validation layer\n"
        "  -h, --help           this help\n";
  if (command == "lights")
    return
        "usage: vsl lights [SCENE] [options]\n"
        "  Traces light paths into virtual lights, sizes each by its k nearest\n"
        "  neighbours, and prints a summary (power per bounce, radii).\n"
        "\n"
        "  --lights N           target number of virtual lights (default 10000)\n"
        "  --seed S             random seed (default 1)\n"
        "  --radius-k K         radius from the K-th nearest light (default 10)\n"
        "  --radius-scale S     radius = S * that distance (default 2)\n"
        "  --radius-constant F  constant radius F * scene bounding radius instead\n"
        "  --max-depth D        longest light path in scattering events (default 32):\n"
        "                       records up to bounce D - 1\n"
        "  --env FILE           environment light: an equirectangular .exr or .hdr, +Y up\n"
        "  --env-rotate DEG     turn the environment about +Y\n"
        "  --sky R,G,B          a uniform sky of that radiance (a scene with no light gets 1,1,1)\n"
        "  --subdivide N        split the non-emissive triangles until the scene has N\n"
        "  --json FILE          write the summary as JSON\n"
        "  --quiet              no progress on stderr\n"
        "  -h, --help           this help\n";
  if (command == "compare")
    return
        "usage: vsl compare IMAGE REFERENCE [options]\n"
        "  Compares two EXRs of the same size over R, G, B (alpha ignored) and prints\n"
        "  one line per metric: rmse, relmse ((x-r)^2/(r^2+0.01)), smape (0..1),\n"
        "  mae, luminance_ratio (Rec. 709, image over reference), fraction_over\n"
        "  (pixels whose RGB-mean relative squared error exceeds --threshold),\n"
        "  nonfinite (image pixels with NaN/Inf, left out of the rest) and pixels.\n"
        "  A reference with NaN/Inf values is refused.\n"
        "\n"
        "  --json FILE            write the metrics as JSON\n"
        "  --error-image FILE     write the per-channel (x-r)^2/(r^2+0.01) as an EXR\n"
        "  --diff-png FILE        a picture of the bias: red where the image is brighter\n"
        "                         than the reference, blue where darker, white where\n"
        "                         equal; (x-r)/sqrt(r^2+0.01) on luminance, black where\n"
        "                         the image is not finite\n"
        "  --diff-range D         the difference at full colour (default 0.5)\n"
        "  --threshold T          per-pixel relative squared error for fraction_over\n"
        "                         (default 0.01)\n"
        "  --fail-above M=VALUE   exit with status 4 if metric M is above VALUE\n"
        "                         (repeatable; NaN counts as above)\n"
        "  -h, --help             this help\n";
  if (command == "merge")
    return
        "usage: vsl merge OUT.exr PART.exr...\n"
        "  Joins the parts of one render into OUT.exr: tiles (vsl render --crop) into\n"
        "  the whole image, and pass ranges (--passes) into their mean, weighted by\n"
        "  their passes. The parts must share the scene and every setting but the crop\n"
        "  and the passes, the tiles must cover the image exactly once, and every tile\n"
        "  must have the same pass ranges, none overlapping. Written atomically.\n"
        "\n"
        "  --quiet              no summary on stderr\n"
        "  -h, --help           this help\n";
  if (command == "devices")
    return "usage: vsl devices\n  Lists the Vulkan devices and their indices for --device.\n\n  --validate           enable the Khronos validation layer\n  -h, --help           this help\n";
  return
      "usage: vsl <command> [options]\n"
      "  vsl renders glossy global illumination with virtual spherical lights.\n"
      "\n"
      "commands:\n"
      "  render    render a scene headless to EXR and PNG\n"
      "  view      open an interactive viewer window\n"
      "  bench     benchmark the renderer's stages (Google Benchmark)\n"
      "  lights    trace virtual lights and summarise them\n"
      "  compare   error metrics of an EXR against a reference EXR\n"
      "  merge     join the tiles and pass ranges of a render made in parts\n"
      "  devices   list Vulkan devices\n"
      "  help      this help; 'vsl help render' for a command's options\n"
      "  version   print the version\n";
}

namespace {

// The flags a command takes are the ones its help lists (view takes the
// render options too): one home per option, and a flag that would be
// ignored is refused instead.
bool listed_in(const std::string& text, const std::string& flag) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line.rfind("  -", 0) != 0) continue;
    // "  -o FILE", "  -h, --help", "  --rows-on host|gpu": the names before the description.
    std::size_t p = 2;
    while (p < line.size() && line[p] == '-') {
      const std::size_t q = line.find_first_of(" ,", p);
      if (line.compare(p, q == std::string::npos ? std::string::npos : q - p, flag) == 0) return true;
      if (q == std::string::npos || line.compare(q, 2, ", ") != 0) break;
      p = q + 2;
    }
  }
  return false;
}

// The render flags that only some methods read, and those methods: given
// with another --method (or with --budget, which runs pt or
// vsl-progressive), they would be ignored.
struct MethodFlag {
  const char* flag;
  bool (*applies)(Method);
  const char* methods;
};

bool many(Method m) { return is_many_light(m) || m == Method::VslProgressive; }
bool vsl_only(Method m) { return m == Method::Vsl || m == Method::VslProgressive; }
bool gpu(Method m) { return m != Method::Pt; }

constexpr const char* kManyLight = "the many-light methods (vsl, vsl-progressive, vpl, vpl-clamped)";
constexpr const char* kVsl = "vsl and vsl-progressive";
constexpr const char* kShadowMapped = "the shadow-mapped methods (all but pt)";
constexpr const char* kGpu = "the GPU methods (all but pt, which runs on the CPU)";

const MethodFlag kMethodFlags[] = {
    {"--lights", many, kManyLight},
    {"--rows", many, kManyLight},
    {"--cols", many, kManyLight},
    {"--rows-on", many, kManyLight},
    {"--columns-pass", many, kManyLight},
    {"--light-cull", many, kManyLight},
    {"--radius-k", vsl_only, kVsl},
    {"--radius-scale", vsl_only, kVsl},
    {"--vsl-samples", vsl_only, kVsl},
    {"--vsl-crease", vsl_only, kVsl},
    {"--radius-alpha", [](Method m) { return m == Method::VslProgressive; }, "vsl-progressive"},
    {"--clamp", [](Method m) { return m == Method::VplClamped; }, "vpl-clamped"},
    {"--area-samples", [](Method m) { return m == Method::Direct; }, "direct"},
    {"--indirect-only", [](Method m) { return m != Method::Direct; }, "every method but direct (the direct light alone)"},
    {"--time-limit", is_progressive, "pt and vsl-progressive"},
    {"--checkpoint", is_progressive, "pt and vsl-progressive"},
    {"--shadow-res", gpu, kShadowMapped},
    {"--shadow-cull", gpu, kShadowMapped},
    {"--shadow-simplify", gpu, kShadowMapped},
    {"--env-samples", gpu, "the shadow-mapped methods (all but pt; the path tracer samples the environment itself)"},
    {"--device", gpu, kGpu},
    {"--validate", gpu, kGpu},
};

bool takes_flag(const std::string& command, const std::string& flag) {
  const std::string f = flag == "-q" ? "--quiet" : flag == "--output" ? "-o" : flag;
  if (f == "--help" || f == "-h") return true;
  if (command == "view" && listed_in(usage("render"), f)) return true;
  return listed_in(usage(command), f);
}

}  // namespace

Options parse_options(int argc, const char* const* argv) {
  Options o;
  for (int i = 0; i < argc; ++i) o.args.emplace_back(argv[i]);
  if (argc < 2) fail("no command given (try 'vsl help')");
  o.command = argv[1];
  if (o.command == "-h" || o.command == "--help") { o.command = "help"; return o; }
  if (o.command == "--version") { o.command = "version"; return o; }
  if (o.command == "help") {
    if (argc > 2) o.scene = argv[2];
    return o;
  }
  if (o.command != "render" && o.command != "view" && o.command != "bench" && o.command != "lights" && o.command != "compare" &&
      o.command != "merge" && o.command != "devices" && o.command != "version")
    fail("unknown command '", o.command, "' (try 'vsl help')");

  bool have_scene = false;
  RenderSettings& r = o.render;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail(a, ": missing value");
      return argv[++i];
    };
    if (!a.empty() && a[0] == '-') o.given.insert(a);
    if (a == "-h" || a == "--help") o.help = true;
    else if (a == "-o" || a == "--output") o.exr = value();
    else if (a == "--png") o.png = value();
    else if (a == "--stats") o.stats = value();
    else if (a == "--device") o.device = value();
    else if (a == "--res") parse_res(value(), r.width, r.height);
    else if (a == "--spp") r.spp = int(parse_int(a, value(), 1, 1 << 20));
    else if (a == "--seed") r.seed = std::uint64_t(parse_int(a, value(), 0, std::numeric_limits<long long>::max()));
    else if (a == "--area-samples") r.area_samples = int(parse_int(a, value(), 0, 1 << 20));
    else if (a == "--shadow-res") r.shadow_resolution = r.light_shadow_resolution = int(parse_int(a, value(), 16, 16384));
    else if (a == "--shadow-simplify") r.shadow_simplify = parse_float(a, value(), 0.0, 0.5);
    else if (a == "--shadow-cull") r.shadow_cull = parse_switch(a, value());
    else if (a == "--light-cull") r.light_cull = parse_switch(a, value());
    else if (a == "--method") r.method = parse_method(value());
    else if (a == "--rows") r.rows = int(parse_int(a, value(), 1, 4096));
    else if (a == "--rows-on") r.rows_device = parse_rows_device(value());
    else if (a == "--columns-pass") r.columns_pass = parse_columns_pass(value());
    else if (a == "--cols") r.cols = int(parse_int(a, value(), 0, 1 << 24));
    else if (a == "--vsl-samples") r.vsl_samples = parse_float(a, value(), 1e-3, 64.0);
    else if (a == "--vsl-crease") r.vsl_crease = parse_switch(a, value());
    else if (a == "--clamp") r.clamp = parse_float(a, value(), 1e-12, 1e12);
    else if (a == "--indirect-only") r.indirect_only = true;
    else if (a == "--pixel-centres") r.pixel_centres = true;
    else if (a == "--crop") parse_crop(value(), r.crop);
    else if (a == "--passes") parse_passes(value(), r.pass_first, r.pass_end);
    else if (a == "--max-depth") r.max_depth = int(parse_int(a, value(), 1, 1024));
    else if (a == "--time-limit") r.time_limit = parse_float(a, value(), 1e-3, 1e7);
    else if (a == "--budget") o.budget = parse_double(a, value(), 0.1, 1e6);
    else if (a == "--checkpoint") r.checkpoint = int(parse_int(a, value(), 1, 1 << 24));
    else if (a == "--exposure") o.exposure = parse_float(a, value(), -64.0, 64.0);
    else if (a == "--validate") o.validate = true;
    else if (a == "--lights") o.lights = std::uint64_t(parse_int(a, value(), 1, 100000000));
    else if (a == "--radius-k") o.radius_k = int(parse_int(a, value(), 1, 1000));
    else if (a == "--radius-scale") o.radius_scale = parse_float(a, value(), 1e-6, 1e6);
    else if (a == "--radius-alpha") r.radius_alpha = parse_float(a, value(), 1e-3, 1.0);
    else if (a == "--radius-constant") o.radius_constant = parse_float(a, value(), 1e-9, 10.0);
    else if (a == "--json") o.json = value();
    else if (a == "--error-image") o.error_image = value();
    else if (a == "--diff-png") o.diff_png = value();
    else if (a == "--diff-range") o.diff_range = parse_float(a, value(), 1e-6, 1e6);
    else if (a == "--threshold") o.threshold = parse_double(a, value(), 0.0, std::numeric_limits<double>::max());
    else if (a == "--fail-above") o.fail_above.push_back(parse_fail_above(value()));
    else if (a == "--quiet" || a == "-q") r.quiet = true;
    else if (a == "--check") r.check = true;
    else if (a == "--look-at") o.look_at = parse_look_at(value());
    else if (a == "--fov") o.fov_degrees = parse_float(a, value(), 1e-3, 179.0);
    else if (a == "--env") o.env = value();
    else if (a == "--env-rotate") o.env_rotate_degrees = parse_float(a, value(), -1e6, 1e6);
    else if (a == "--sky") o.sky = parse_rgb(a, value());
    else if (a == "--env-samples") r.env_samples = int(parse_int(a, value(), 1, 1 << 16));
    else if (a == "--subdivide") o.subdivide = std::size_t(parse_int(a, value(), 1, 1 << 28));
    else if (a == "--frames" && o.command == "view") o.frames = int(parse_int(a, value(), 1, 1 << 30));
    else if (a == "--screenshot" && o.command == "view") o.screenshot = value();
    else if (a == "--camera-path" && o.command == "view") o.camera_path = value();
    else if (a == "--window-shot" && o.command == "view") o.window_shot = value();
    else if (a == "--quick" && o.command == "bench") o.quick = true;
    else if (a == "--filter" && o.command == "bench") o.filter = value();
    else if (a == "--repetitions" && o.command == "bench") o.repetitions = int(parse_int(a, value(), 1, 1000));
    else if (a == "--list" && o.command == "bench") o.list = true;
    else if (!a.empty() && a[0] == '-') fail("unknown option '", a, "' (try 'vsl help ", o.command, "')");
    else if (o.command == "merge" && o.exr.empty()) o.exr = a;
    else if (o.command == "merge") o.parts.push_back(a);
    else if (o.command == "compare" && o.image.empty()) o.image = a;
    else if (o.command == "compare" && o.reference.empty()) o.reference = a;
    else if ((o.command == "render" || o.command == "view" || o.command == "lights") && !have_scene) {
      o.scene = a;
      have_scene = true;
    }
    else fail("unexpected argument '", a, "'");
  }
  for (const std::string& flag : o.given)
    if (!takes_flag(o.command, flag))
      fail(flag, " does not apply to 'vsl ", o.command, "' (see 'vsl help ", o.command, "')");
  if (!o.env.empty() && o.sky) fail("--env and --sky: choose one environment");
  if (o.budget > 0.0)
    for (const char* f : {"--method", "--spp", "--time-limit", "--lights", "--rows", "--cols"})
      if (o.given.count(f)) fail("--budget chooses the method and its settings: drop ", f);
  if (o.budget > 0.0)
    for (const char* f : {"--crop", "--passes"})
      if (o.given.count(f)) fail("--budget plans a whole render: drop ", f);
  if (o.command == "view") {
    for (const char* f : {"--crop", "--passes"})
      if (o.given.count(f)) fail(f, " is for 'vsl render' (parts of an image for vsl merge), not the viewer");
    // The viewer adds one pass per frame until closed and writes only --screenshot.
    for (const char* f : {"-o", "--output", "--png", "--spp", "--time-limit", "--checkpoint", "--check"})
      if (o.given.count(f))
        fail(f, " is for 'vsl render', not the viewer (it refines one pass per frame; --frames, --screenshot)");
  }
  if (o.command == "render")
    for (const MethodFlag& f : kMethodFlags) {
      if (!o.given.count(f.flag)) continue;
      if (o.budget > 0.0 && !f.applies(Method::Pt) && !f.applies(Method::VslProgressive))
        fail(f.flag, " applies to ", f.methods, ", which --budget never runs (it runs pt or vsl-progressive)");
      if (o.budget <= 0.0 && !f.applies(r.method))
        fail(f.flag, " applies to ", f.methods, ", not --method ", method_name(r.method));
    }
  // --cols 0 shades every light (brute force): MRCS samples no rows.
  if (o.command == "render" && o.budget <= 0.0 && r.cols == 0)
    for (const char* f : {"--rows", "--rows-on"})
      if (o.given.count(f)) fail(f, " applies to MRCS (--cols N > 0); --cols 0 shades every light and samples no rows");
  if (o.given.count("--passes")) {
    if (!is_progressive(r.method))
      fail("--passes: method ", method_name(r.method), " renders in one pass; use pt or vsl-progressive");
    if (r.pass_end > r.spp) fail("--passes ", r.pass_first, ":", r.pass_end, ": past --spp ", r.spp);
  }
  if (o.given.count("--crop") && (r.width < 1 || r.height < 1 || crop_rect(r).width() < 1 || crop_rect(r).height() < 1))
    fail("--crop: the window holds no pixel of the ", r.width, "x", r.height, " image");
  r.lights = o.lights;
  r.radius_k = o.radius_k;
  r.radius_scale = o.radius_scale;
  r.cluster_seed = r.seed;
  if (o.command == "merge" && !o.help && o.parts.empty())
    fail("merge: expected OUT.exr and at least one PART.exr (try 'vsl help merge')");
  if (o.command == "compare" && !o.help) {
    if (o.reference.empty()) fail("compare: expected IMAGE and REFERENCE (try 'vsl help compare')");
    const std::pair<const char*, const std::string*> outs[] = {
        {"--json", &o.json}, {"--error-image", &o.error_image}, {"--diff-png", &o.diff_png}};
    for (std::size_t i = 0; i < std::size(outs); ++i)
      for (std::size_t j = i + 1; j < std::size(outs); ++j)
        if (!outs[i].second->empty() && *outs[i].second == *outs[j].second)
          fail(outs[i].first, " and ", outs[j].first, " name the same file '", *outs[i].second, "'");
  }
  if (o.command == "view" && !o.help) {
    if (!o.given.count("--res")) r.width = 1280, r.height = 720;
    if (!o.given.count("--rows")) r.rows = 100;
    if (!o.given.count("--cols")) r.cols = 32;
    if (!o.screenshot.empty()) {
      const std::string ext = std::filesystem::path(o.screenshot).extension().string();
      if (ext != ".exr" && ext != ".png") fail("--screenshot: expected a .exr or .png file name, got '", o.screenshot, "'");
    }
    if (!o.window_shot.empty()) {
      if (std::filesystem::path(o.window_shot).extension() != ".png")
        fail("--window-shot: expected a .png file name, got '", o.window_shot, "'");
      if (o.frames == 0) fail("--window-shot needs --frames N (it captures the last frame)");
    }
  }
  if (o.command == "render" && !o.help) {
    if (o.exr.empty()) o.exr = stem(o.scene) + ".exr";
    if (o.png.empty()) o.png = std::filesystem::path(o.exr).replace_extension(".png").string();
    if (o.exr == o.png) fail("-o and --png name the same file '", o.exr, "'");
  }
  return o;
}

}  // namespace vsl
