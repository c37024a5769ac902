#pragma once
// A job's signature: one digest over its expanded command, canonical params JSON, the content of
// every input and program, and its output names. Equal signature and intact outputs mean the job
// is up to date; time stamps never decide. explain_change() says what differs, old -> new.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow/file_hashes.h"
#include "flow/graph.h"

namespace flow {

// nullopt while an input has no digest (it is still to be made).
std::optional<Digest> job_signature(const Graph& graph, JobId job, FileHashes& hashes);

// {path: hex digest} of the job's inputs and programs, as recorded in provenance.
nlohmann::json digest_map(const Graph& graph, const std::vector<FileId>& files, FileHashes& hashes);

// Reasons such as "params.material.young: 6e10 -> 2.8e10", "input changed: a.txt",
// "code changed: bin/sim", "command changed: 'old' -> 'new'", comparing with the recorded provenance.
// Without `inputs_known` (inputs still to be regenerated) only the command and params are compared.
std::vector<std::string> explain_change(const Graph& graph, JobId job, FileHashes& hashes,
                                        const std::string& recorded_provenance, bool inputs_known);

}  // namespace flow
