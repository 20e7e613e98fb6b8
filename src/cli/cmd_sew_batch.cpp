// seamster-cli sew-batch PATTERN... --body BODY --out DIR: sew many patterns, one result folder each
// (garment, report, series, log, previews), and a summary table. Every pattern runs in its own
// `seamster-cli sew` process, so a crash or a failure in one can never stop or corrupt the others.
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "args.h"
#include "commands.h"
#include "seamster/io/atomic_file.h"

extern char** environ;

namespace seamster::cli {
namespace {

namespace fs = std::filesystem;

struct Job {
  std::string pattern;
  fs::path dir;
  std::vector<std::vector<std::string>> steps;  // seamster-cli argument lists, run in order
  std::size_t next = 0;
  int exitCode = 0;
};

// Starts `self args...` with stdout and stderr appended to `log`. Returns the child's pid or -1.
pid_t spawn(const std::string& self, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> all{self};
  all.insert(all.end(), args.begin(), args.end());
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

struct Row {
  std::string pattern, status = "failed", time = "", gap = "", penetrations = "", selfIntersections = "",
                       strain = "", vertices = "";
};

std::string fixed(const nlohmann::json& v, int digits) {
  if (!v.is_number()) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return buf;
}

Row summarise(const Job& job) {
  Row row;
  row.pattern = job.dir.filename().string();
  std::ifstream in(job.dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  if (report.is_discarded() || !report.contains("result")) return row;  // no report: the run failed
  const nlohmann::json& r = report["result"];
  row.status = job.exitCode == 0 ? r.value("status", "failed") : "failed";
  row.vertices = std::to_string(report["mesh"].value("vertices", 0));
  row.time = fixed(r["wall_s"], 1);
  row.gap = fixed(r["seam_gap_max_mm"], 2);
  row.penetrations = std::to_string(r.value("body_penetrating_vertices", -1));
  row.selfIntersections = std::to_string(r.value("self_intersections", -1));
  row.strain = fixed(r["strain_p95"], 4);
  return row;
}

std::string tables(const std::vector<Row>& rows, bool markdown) {
  const char* header[] = {"pattern", "vertices", "status", "time_s", "seam_gap_max_mm", "body_penetrating_vertices",
                          "self_intersections", "strain_p95"};
  std::ostringstream o;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) o << (markdown ? "| " : (i ? "," : "")) << cells[i] << (markdown ? " " : "");
    o << (markdown ? "|\n" : "\n");
  };
  line(std::vector<std::string>(std::begin(header), std::end(header)));
  if (markdown) line(std::vector<std::string>(8, "---"));
  for (const Row& r : rows)
    line({r.pattern, r.vertices, r.status, r.time, r.gap, r.penetrations, r.selfIntersections, r.strain});
  return o.str();
}

}  // namespace

int runSewBatch(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"body", true, "body mesh every pattern is sewn onto (default: each document's scene body)"},
      {"out", true, "output folder (required): one sub-folder per pattern plus summary.csv and summary.md"},
      {"jobs", true, "patterns sewn at the same time (default 1)"},
      {"preview", false, "also render front.png and side.png of each garment on the body"},
      {"edge-length", true, "mesh edge length in mm, passed to sew"},
      {"max-frames", true, "frame limit, passed to sew"},
      {"method", true, "integrator, passed to sew"},
      {"arrange", false, "place the panels on arrangement cylinders around the body, passed to sew"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("sew-batch", "PATTERN... --out DIR [--body BODY] [--jobs N] [--preview]",
                           "Sews every pattern (Seamster or GarmentCode files) in its own process and writes\n"
                           "DIR/<pattern>/{garment.glb, report.json, series.csv, sew.log[, front.png, side.png]}\n"
                           "and DIR/summary.{csv,md}. Exits 1 if any pattern failed; the others still run.",
                           specs);
    return kExitOk;
  }
  if (args.positional().empty()) throw UsageError("no pattern given");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  const int jobs = args.integer("jobs", 1);
  if (jobs < 1) throw UsageError("--jobs must be at least 1");

  std::error_code ec;
  const std::string self = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    std::cerr << "error: cannot find the seamster-cli executable: " << ec.message() << "\n";
    return kExitInvalidInput;
  }
  fs::create_directories(*out, ec);
  if (ec) {
    std::cerr << "error: " << *out << ": " << ec.message() << "\n";
    return kExitInvalidInput;
  }

  std::vector<Job> all;
  std::map<std::string, int> seen;
  for (const std::string& pattern : args.positional()) {
    std::string name = fs::path(pattern).stem().string();
    if (const int n = seen[name]++; n > 0) name += "_" + std::to_string(n + 1);
    Job job{pattern, fs::path(*out) / name, {}, 0, 0};
    fs::create_directories(job.dir, ec);
    fs::remove(job.dir / "sew.log", ec);
    fs::remove(job.dir / "report.json", ec);
    const std::string garment = (job.dir / "garment.glb").string();
    std::vector<std::string> sew{"sew", pattern, "--out", garment, "--report", (job.dir / "report.json").string(),
                                 "--series", (job.dir / "series.csv").string()};
    for (const char* pass : {"body", "edge-length", "max-frames", "method"})
      if (const auto v = args.value(pass)) sew.insert(sew.end(), {std::string("--") + pass, *v});
    if (args.flag("arrange")) sew.push_back("--arrange");
    job.steps.push_back(sew);
    if (args.flag("preview"))
      for (const char* view : {"front", "side"}) {
        std::vector<std::string> render{"render", garment, "--out", (job.dir / (std::string(view) + ".png")).string(),
                                        "--view", view};
        if (const auto b = args.value("body")) render.insert(render.end(), {"--body", *b});
        job.steps.push_back(render);
      }
    all.push_back(std::move(job));
  }

  // A small process pool: each job runs its steps in order; a failed step ends that job only.
  std::map<pid_t, std::size_t> running;
  std::size_t queued = 0;
  const auto launch = [&](std::size_t j) {
    Job& job = all[j];
    const pid_t pid = spawn(self, job.steps[job.next++], job.dir / "sew.log");
    if (pid < 0) {
      job.exitCode = 127;
      return false;
    }
    running[pid] = j;
    return true;
  };
  while (queued < all.size() || !running.empty()) {
    while (queued < all.size() && static_cast<int>(running.size()) < jobs) {
      std::cout << "sewing " << all[queued].pattern << "\n" << std::flush;
      launch(queued++);
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t j = it->second;
    running.erase(it);
    Job& job = all[j];
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != 0) {
      job.exitCode = code;
      std::cerr << "error: " << job.pattern << ": step '" << job.steps[job.next - 1][0] << "' exited " << code
                << " (see " << (job.dir / "sew.log").string() << ")\n";
    } else if (job.next < job.steps.size()) {
      launch(j);
    }
  }

  std::vector<Row> rows;
  bool anyFailed = false;
  for (const Job& job : all) {
    rows.push_back(summarise(job));
    anyFailed = anyFailed || rows.back().status == "failed" || job.exitCode != 0;
  }
  const std::string csv = tables(rows, false), md = tables(rows, true);
  bool written = writeFileAtomically(fs::path(*out) / "summary.csv", csv, {false, {}}).empty();
  written = writeFileAtomically(fs::path(*out) / "summary.md", md, {false, {}}).empty() && written;
  std::cout << md;
  if (!written) std::cerr << "error: cannot write the summary in " << *out << "\n";
  return anyFailed || !written ? kExitInvalidInput : kExitOk;
}

}  // namespace seamster::cli
