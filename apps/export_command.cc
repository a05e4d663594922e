#include <csignal>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "apps/commands.h"
#include "common/file_util.h"
#include "common/progress.h"
#include "replay/contact_export.h"

namespace wb {

namespace {

// Set by SIGINT/SIGTERM; the export stops at the next progress check and
// its temporary file is removed.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void OnExportInterrupt(int) { g_interrupted = 1; }  // C linkage: a name of its own

struct ExportArgs {
  std::string dataset;
  std::string output;
  ContactExportOptions options;
  bool quiet = false;
};

void RunExportCommand(ExportArgs& args) {
  if (args.options.compression == "none") args.options.compression = "";  // MCAP's name for it
  std::signal(SIGINT, OnExportInterrupt);
  std::signal(SIGTERM, OnExportInterrupt);
  ProgressLine progress("exporting " + args.options.configuration);
  const ContactExportSummary summary = ExportContacts(args.dataset, args.options, args.output, [&](double fraction) {
    if (g_interrupted) throw std::runtime_error("interrupted; no export written to '" + args.output + "'");
    if (!args.quiet) progress.Update(fraction);
  });
  if (!args.quiet) progress.Finish();
  std::printf("export       %s\n", args.output.c_str());
  std::printf("sha256       %s\n", Sha256OfFile(args.output).c_str());
  std::printf("dataset      %s (sha256 %s)\n", args.dataset.c_str(), summary.dataset_sha256.c_str());
  std::printf("whiskers     %d enabled (configuration %s)\n", summary.enabled_whiskers,
              args.options.configuration.c_str());
  std::printf("frames       %llu PointCloud2 on /whiskers/contacts, each with /odom and /tf\n",
              static_cast<unsigned long long>(summary.frames));
  std::printf("contacts     %llu points in %llu frames\n", static_cast<unsigned long long>(summary.contacts),
              static_cast<unsigned long long>(summary.frames_with_contacts));
}

}  // namespace

void AddExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export what the replay's estimators see for a ROS 2 SLAM: per frame the contact tips of one whisker "
      "configuration as sensor_msgs/msg/PointCloud2 in base_link on /whiskers/contacts, with /odom, /tf and "
      "/tf_static (MCAP, docs/dataset.md)");
  cmd->add_option("dataset", args->dataset, "Dataset written by 'whiskerbench simulate' (.mcap)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "File to write (.mcap); written whole or not at all")->required();
  cmd->add_option("--config", args->options.configuration,
                  "Whisker configuration whose contacts are exported: N1..N8, S1..S8, custom:<list> (as replay)")
      ->capture_default_str();
  cmd->add_option("--compression", args->options.compression,
                  "MCAP chunk compression: zstd (smallest), lz4 (fastest to read) or none; the messages are the same")
      ->check(CLI::IsMember({"none", "zstd", "lz4"}))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->callback([args] { RunExportCommand(*args); });
}

}  // namespace wb
