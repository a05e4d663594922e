#include <cstdio>
#include <memory>

#include "apps/commands.h"
#include "golden/renderer.h"
#include "replay/run_snapshot.h"

namespace wb {

namespace {

struct RenderArgs {
  std::string run_dir;
  std::string output;
  std::string view = "top";
  SnapshotOptions options;
};

void RunRender(RenderArgs& args) {
  args.options.view = args.view == "side" ? SnapshotOptions::View::kSide : SnapshotOptions::View::kTop;
  std::string error;
  if (!args.options.IsValid(&error)) throw std::invalid_argument("render: " + error);
  const std::string output = args.output.empty() ? args.run_dir + "/snapshot_" + args.view + ".png" : args.output;
  RenderRunSnapshot(args.run_dir, args.options, output);
  const RendererInfo& info = OffscreenRendererInfo();
  std::printf("snapshot     %s (%d x %d px, %s view)\nrenderer     %s, OpenGL %s\n", output.c_str(),
              args.options.width_px, args.options.height_px, args.view.c_str(), info.renderer.c_str(),
              info.version.c_str());
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a replay run as a PNG: the map coloured by height with ground truth, odometry and estimate");
  cmd->add_option("run", args->run_dir, "Run folder written by 'whiskerbench replay' or 'study'")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args->output, "PNG to write (default: RUN/snapshot_<view>.png)");
  cmd->add_option("--view", args->view, "top (x-y) or side (x-z)")
      ->check(CLI::IsMember({"top", "side"}))
      ->capture_default_str();
  cmd->add_option("--width", args->options.width_px, "Image width in pixels")->capture_default_str();
  cmd->add_option("--height", args->options.height_px, "Image height in pixels")->capture_default_str();
  cmd->callback([args] { RunRender(*args); });
}

}  // namespace wb
