#pragma once
// A batch manifest (docs/batch.md): the jobs of `musco batch`, each one musco command with its
// setup file and option overrides.
//
//   results = "results"              # where every job's folder goes (relative to this file)
//   jobs = 2                         # jobs run at once (--jobs wins)
//   [defaults.inverse]               # options for every job of one command
//   mesh-interval = 0.05
//   [[job]]
//   name = "{trial}-inverse"         # the job's folder: results/<name>/
//   command = "inverse"
//   setup = "setup/{trial}.toml"     # optional, relative to this file
//   each = { trial = ["walk1", "walk2"] }   # one job per combination ({var} substituted)
//   kinematics = "data/{trial}_ik.mot"      # any other key: an option of the command
//   [[job]]
//   name = "{trial}-verify"
//   command = "verify"
//   solution = "@{trial}-inverse/solution.sto"   # another job's output: a dependency
//   after = ["..."]                  # extra dependencies (order only)
//   run-after-failure = true         # run even when a dependency failed (a report of it)
//
// This layer checks the structure (names, expansion, references, cycles); which option keys a
// command accepts, and which of them are paths, the command line knows (cli/batch_command).
#include <string>
#include <vector>

namespace musco::batch {

/// One `key = value` of a job: arrays joined by commas, `true` as "true" (a flag; `false` keys
/// are dropped, as in setup files), numbers in the shortest text that reads back.
struct ManifestOption {
  std::string key;  ///< dashes, as the long option (`mesh_interval` is read as `mesh-interval`)
  std::string value;
  int line = 0;
};

struct ManifestJob {
  std::string name, command;
  std::string setup;  ///< the setup file (absolute or relative to the working folder), or empty
  int setupLine = 0;
  std::vector<ManifestOption> options;  ///< [defaults.<command>] first, then the job's own
  std::vector<int> dependencies;        ///< indices of the jobs this one waits for
  bool runAfterFailure = false;         ///< `run-after-failure = true`
  int line = 0;                         ///< of its [[job]] table
};

struct Manifest {
  std::string file;
  std::string folder;   ///< the manifest's folder: relative paths in it are relative to this
  std::string results;  ///< the results folder (folder-relative paths resolved)
  int concurrency = 1;  ///< `jobs =`, the default of --jobs
  std::vector<ManifestJob> jobs;
};

/// Reads and expands a manifest. Throws InputError "file:line: …" naming the key for anything
/// malformed: invalid TOML, unknown top-level or job key types, a duplicate name, an undefined
/// {var}, a reference to no job, a dependency cycle.
Manifest readManifest(const std::string& path);

/// "@job/file" → the job it names ("job"), or empty when `value` is not a reference.
std::string referencedJob(const std::string& value);
/// "@job/file" with the job's folder `folder` → "<folder>/file"; other values unchanged.
std::string resolveReference(const std::string& value, const std::string& folder);

/// Jobs in an order where each comes after its dependencies (manifest order otherwise).
std::vector<int> topologicalOrder(const Manifest& manifest);

}  // namespace musco::batch
