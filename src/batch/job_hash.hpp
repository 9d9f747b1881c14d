#pragma once
// What a job's result depends on, as one hash: musco's version, the command, every argument
// (outputs by their name in the job's folder) and the content of every input file. For an
// ExternalLoads file (.xml) the data file its <datafile> names is hashed too: it is read with
// it. Other files that an input names inside itself (a problem file's model, a model's
// geometry) are not followed: change their name, or rerun the job by deleting its folder.
//
// The hash is 64-bit FNV-1a (offset basis 14695981039346656037, prime 1099511628211), written
// as 16 hex digits: it detects changes, it is not meant to resist tampering.
#include <cstdint>
#include <string>

#include "batch/job.hpp"

namespace musco::batch {

/// FNV-1a of `bytes`, continuing from `hash`.
uint64_t fnv1a(const std::string& bytes, uint64_t hash = 14695981039346656037ull);

/// The hash of a file's bytes ("missing" and "folder" hashed for what is not a regular file;
/// a folder hashes the names and contents of the files in it).
uint64_t hashFileContent(const std::string& path);

std::string hashJob(const Job& job, const std::string& version);

}  // namespace musco::batch
