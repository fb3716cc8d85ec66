// frame_bench: what drawing frames costs. Renders N frames of the default-sized scene (20 x 20 m,
// 7 blocks, 6 robots) and of a 60-robot scene, and prints the median draw and PNG-write times,
// the first frame and the context creation.
//
//   frame_bench [--frames N] [--size WxH] [--supersample S] [--work-ms MS] [--out DIR]
//
// --work-ms: simulated work between frames in the FrameRecorder case (default 15).
// --out DIR keeps one PNG of each scene there (default: a temporary folder, removed after).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "collbing/render/frame_recorder.h"
#include "collbing/render/frames.h"
#include "collbing/render/renderer.h"
#include "scene_description.h"

namespace {

using collbing::render::Scene;
using collbing::render::SceneBlock;
using collbing::render::SceneRobot;
using collbing::render::SceneStructure;
using collbing::render::Vec2;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

/// SplitMix64: the same scenes on every machine.
struct Rng {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

SceneStructure row(const char* name, double x, double y, int cells) {
  SceneStructure s;
  s.name = name;
  s.def.origin = {x, y};
  s.def.direction = {1.0, 0.0};
  s.def.approach_normal = {0.0, -1.0};
  s.def.cell_size = 0.5;
  s.def.cell_count = cells;
  return s;
}

/// The default scenario's geometry (configs/CollBingEnvironment.xml) with `robots` robots,
/// `blocks` blocks and, at `frame`, robots moved a little so frames differ.
Scene makeScene(int robots, int blocks, int frame) {
  Scene s;
  s.description = collbing::app::describeApplication("construction");
  s.structures = {row("Building site", 7.0, 17.5, 7), row("B tower", 12.5, 17.5, 2),
                  row("C tower", 4.0, 17.5, 2)};
  Rng rng{42};
  const std::uint8_t types[] = {0, 0, 0, 1, 1, 2, 2};
  for (int i = 0; i < blocks; ++i) {
    SceneBlock b;
    b.position = {1.0 + 18.0 * rng.uniform(), 2.5 + 12.5 * rng.uniform()};
    b.angle = rng.uniform() * std::numbers::pi;
    b.size = 0.4;
    b.kind = types[i % 7];
    b.identified = i % 2 == 0;
    s.blocks.push_back(b);
  }
  const char* tasks[] = {"Search", "Push-object-A", "Push-object-B", "Go-to-site", "Idle"};
  for (int i = 0; i < robots; ++i) {
    SceneRobot r;
    r.name = (i % 3 == 0 ? "s" : i % 3 == 1 ? "ac" : "b") + std::to_string(i + 1);
    r.type = static_cast<std::uint8_t>(i % 3);
    const double a = rng.uniform() * 2.0 * std::numbers::pi + 0.05 * frame;
    r.position = {1.0 + 18.0 * rng.uniform() + 0.02 * frame * std::cos(a),
                  1.0 + 15.0 * rng.uniform() + 0.02 * frame * std::sin(a)};
    r.heading = a;
    r.radius = 0.25;
    r.failed = i == 4;
    r.task = tasks[i % 5];
    for (int k = 0; k < 8; ++k) {
      const double ra = r.heading + k * std::numbers::pi / 4.0;
      const double range = 0.5 + 2.5 * rng.uniform();
      r.sonar.push_back(
          {r.position, {r.position.x + range * std::cos(ra), r.position.y + range * std::sin(ra)}});
    }
    s.robots.push_back(r);
  }
  // Held block in front of robot 2 (an AC agent).
  if (robots > 1 && !s.blocks.empty()) {
    SceneBlock& b = s.blocks[0];
    const SceneRobot& r = s.robots[1];
    b.position = {r.position.x + 0.45 * std::cos(r.heading),
                  r.position.y + 0.45 * std::sin(r.heading)};
    b.angle = r.heading;
    b.held = true;
  }
  for (int i = 0; i + 1 < robots; i += 2) {
    s.messages.push_back({s.robots[i].position, s.robots[i + 1].position, i % 6 == 4});
  }
  s.caption = {frame * 10, frame * 1.0, frame / 20, std::min(frame / 30, 7), 7};
  return s;
}

struct Numbers {
  double first_ms = 0.0;
  double draw_ms = 0.0;
  double png_ms = 0.0;
  double png_kb = 0.0;
};

Numbers measure(collbing::render::Renderer& renderer, int robots, int blocks, int frames,
                const std::filesystem::path& dir, const std::string& keep_name) {
  Numbers n;
  std::vector<double> draw;
  std::vector<double> png;
  std::vector<double> size;
  for (int f = 0; f <= frames; ++f) {
    const Scene scene = makeScene(robots, blocks, f);
    const auto t0 = Clock::now();
    const auto result = renderer.draw(scene);
    const double ms = msSince(t0);
    if (!result.ok) {
      std::fprintf(stderr, "draw failed: %s\n", result.error.c_str());
      std::exit(1);
    }
    if (!result.warning.empty()) {
      std::fprintf(stderr, "note: %s\n", result.warning.c_str());
    }
    if (f == 0) {
      n.first_ms = ms;  // not in the median
    } else {
      draw.push_back(ms);
    }
    const std::filesystem::path path =
        dir / (f == frames / 2 ? keep_name : collbing::render::frameFileName(f));
    std::string error;
    const auto t1 = Clock::now();
    if (!collbing::render::writePng(result.image, path.string(), &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      std::exit(1);
    }
    png.push_back(msSince(t1));
    size.push_back(static_cast<double>(std::filesystem::file_size(path)) / 1024.0);
    if (f != frames / 2) {
      std::filesystem::remove(path);
    }
  }
  n.draw_ms = median(draw);
  n.png_ms = median(png);
  n.png_kb = median(size);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 50;
  int width = 800;
  int height = 800;
  int supersample = collbing::render::RenderOptions{}.supersample;
  double spin_ms = 15.0;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--frames" && has_value) {
      frames = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--size" && has_value) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) {
        std::fprintf(stderr, "--size wants WxH\n");
        return 2;
      }
    } else if (a == "--supersample" && has_value) {
      supersample = std::atoi(argv[++i]);
    } else if (a == "--work-ms" && has_value) {
      spin_ms = std::atof(argv[++i]);
    } else if (a == "--out" && has_value) {
      out = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: frame_bench [--frames N] [--size WxH] [--supersample S] [--work-ms MS] "
                   "[--out DIR]\n");
      return 2;
    }
  }
  namespace fs = std::filesystem;
  const bool temporary = out.empty();
  const fs::path dir =
      temporary ? fs::temp_directory_path() / "collbing_frame_bench" : fs::path(out);
  fs::create_directories(dir);

  collbing::render::RenderOptions options;
  options.supersample = supersample;
  options.draw_sonar = false;
  std::string error;
  auto t0 = Clock::now();
  auto renderer = collbing::render::makeOsMesaRenderer(width, height, options, &error);
  const double first_context_ms = msSince(t0);
  if (renderer == nullptr) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  t0 = Clock::now();
  auto second = collbing::render::makeOsMesaRenderer(width, height, options, &error);
  const double second_context_ms = msSince(t0);
  second.reset();
  collbing::render::RenderOptions sonar_options = options;
  sonar_options.draw_sonar = true;
  auto sonar_renderer = collbing::render::makeOsMesaRenderer(width, height, sonar_options, &error);

  std::printf("renderer: %s, font %s\n", renderer->description().c_str(),
              renderer->fontPath().empty() ? "(none)" : renderer->fontPath().c_str());
  std::printf("frame %dx%d, supersample %d, %d frames per scene (medians; first frame apart)\n",
              width, height, supersample, frames);
  std::printf("context creation: first %.1f ms, next %.1f ms\n", first_context_ms,
              second_context_ms);
  std::printf("%-34s %10s %10s %10s %9s\n", "scene", "first ms", "draw ms", "png ms", "png KiB");
  struct Case {
    const char* name;
    collbing::render::Renderer* r;
    int robots;
    int blocks;
    const char* file;
  };
  const Case cases[] = {
      {"default: 6 robots, 7 blocks", renderer.get(), 6, 7, "bench_default.png"},
      {"default + sonar rays", sonar_renderer.get(), 6, 7, "bench_default_sonar.png"},
      {"60 robots, 70 blocks", renderer.get(), 60, 70, "bench_60.png"},
      {"60 robots, 70 blocks + sonar", sonar_renderer.get(), 60, 70, "bench_60_sonar.png"},
  };
  for (const Case& c : cases) {
    const Numbers n = measure(*c.r, c.robots, c.blocks, frames, dir, c.file);
    std::printf("%-34s %10.2f %10.2f %10.2f %9.1f\n", c.name, n.first_ms, n.draw_ms, n.png_ms,
                n.png_kb);
  }
  {
    // The default frames through a FrameRecorder while this thread stands in for a simulation
    // that needs `spin_ms` between frames: what the simulation thread pays per frame.
    std::vector<double> submit;
    const fs::path rec_dir = dir / "recorder";
    fs::create_directories(rec_dir);
    collbing::render::FrameRecorder recorder(std::move(renderer), rec_dir.string());
    const auto t_all = Clock::now();
    for (int f = 1; f <= frames; ++f) {
      const auto spin = Clock::now();
      while (msSince(spin) < spin_ms) {
      }
      const auto t = Clock::now();
      recorder.submit(f, makeScene(6, 7, f));
      submit.push_back(msSince(t));
    }
    if (!recorder.finish(&error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    const double wall = msSince(t_all);
    std::printf(
        "FrameRecorder, default scene, %.0f ms of work between frames: submit %.3f ms median, "
        "%.2f ms per frame beyond the work\n",
        spin_ms, median(submit), (wall - frames * spin_ms) / frames);
    fs::remove_all(rec_dir);
  }
  if (temporary) {
    fs::remove_all(dir);
  } else {
    std::printf("sample frames kept in %s\n", dir.string().c_str());
  }
  return 0;
}
