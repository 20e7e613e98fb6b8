// The subcommands of seamster-cli. Each lives in its own cmd_<name>.cpp and is listed once in main.cpp.
#pragma once

#include <string>
#include <vector>

namespace seamster::cli {

using CommandArgs = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const CommandArgs& args);
};

int runValidate(const CommandArgs& args);
int runInfo(const CommandArgs& args);
int runMesh(const CommandArgs& args);
int runSew(const CommandArgs& args);
int runRender(const CommandArgs& args);
int runMannequin(const CommandArgs& args);
int runBlock(const CommandArgs& args);
int runImport(const CommandArgs& args);
int runFormat(const CommandArgs& args);
int runSewBatch(const CommandArgs& args);
int runMeasure(const CommandArgs& args);

}  // namespace seamster::cli
