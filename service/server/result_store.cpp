#include "server/result_store.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "server/atomic_file.h"
#include "server/sha256.h"

namespace fs = std::filesystem;

namespace spectra::service {

bool is_valid_job_id(const std::string& id) {
  if (id.empty() || id.size() > kMaxJobIdLength) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

bool is_result_file_name(const std::string& name) {
  if (name.empty() || name.size() > 255 || name[0] == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.';
  });
}

namespace {

bool names_only_result_files(const v1::JobInfo& job) {
  for (const v1::PointFinished& p : job.points())
    for (const v1::ResultFile& f : p.files())
      if (!is_result_file_name(f.name())) return false;
  return true;
}

}  // namespace

ResultStore::ResultStore(std::string root) : root_(std::move(root)) {
  fs::create_directories(root_);
  root_ = fs::canonical(root_).string();
}

std::string ResultStore::job_dir(const std::string& job_id) const {
  if (!is_valid_job_id(job_id)) throw std::invalid_argument("invalid job id '" + job_id + "'");
  return root_ + "/" + job_id;
}
std::string ResultStore::upload_dir(const std::string& job_id) const { return job_dir(job_id) + "/upload"; }
std::string ResultStore::file_path(const std::string& job_id, const std::string& name) const {
  return job_dir(job_id) + "/" + name;
}

void ResultStore::create_job(const std::string& job_id) {
  const std::string dir = job_dir(job_id);
  if (!fs::create_directory(dir)) throw std::runtime_error("job folder '" + dir + "' exists");
  fs::create_directory(upload_dir(job_id));
}

void ResultStore::remove_job(const std::string& job_id) {
  std::error_code ec;
  fs::remove_all(job_dir(job_id), ec);
}

void ResultStore::remove_upload(const std::string& job_id) {
  std::error_code ec;
  fs::remove_all(upload_dir(job_id), ec);
}

void ResultStore::remove_leftovers(const std::string& job_id) {
  remove_upload(job_id);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(job_dir(job_id), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(".partial-", 0) == 0 || (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0))
      fs::remove_all(entry.path(), ec);
  }
}

void ResultStore::write_upload(const std::string& job_id, const std::string& relative_name,
                               const std::string& data) {
  const fs::path path = fs::path(upload_dir(job_id)) / relative_name;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(data.data(), std::streamsize(data.size()));
  if (!out) throw std::runtime_error("cannot write upload '" + relative_name + "'");
}

void ResultStore::write_manifest(const v1::JobInfo& job) {
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  if (!google::protobuf::util::MessageToJsonString(job, &json, options).ok())
    throw std::runtime_error("cannot encode the manifest of job " + job.job_id());
  write_file_atomically(file_path(job.job_id(), "manifest.json"), json);
}

void ResultStore::commit_result(const std::string& job_id, const std::string& temp_path,
                                const std::string& name, v1::ResultFile& file) {
  file.set_name(name);
  file.set_size(fs::file_size(temp_path));
  file.set_sha256(sha256_hex_file(temp_path));
  commit_file(temp_path, file_path(job_id, name));
}

std::vector<v1::JobInfo> ResultStore::load(std::vector<std::string>* problems) {
  std::vector<v1::JobInfo> jobs;
  for (const auto& entry : fs::directory_iterator(root_)) {
    if (!entry.is_directory()) continue;
    const std::string id = entry.path().filename().string();
    const fs::path manifest = entry.path() / "manifest.json";
    if (!is_valid_job_id(id) || !fs::exists(manifest)) continue;
    std::ifstream in(manifest);
    std::stringstream ss;
    ss << in.rdbuf();
    v1::JobInfo job;
    google::protobuf::util::JsonParseOptions options;
    options.ignore_unknown_fields = true;
    if (!google::protobuf::util::JsonStringToMessage(ss.str(), &job, options).ok() || job.job_id() != id) {
      if (problems) problems->push_back(manifest.string() + ": unreadable manifest, job skipped");
      continue;
    }
    if (!names_only_result_files(job)) {
      if (problems) problems->push_back(manifest.string() + ": names a file outside the job's folder, job skipped");
      continue;
    }
    if (job.state() == v1::QUEUED || job.state() == v1::RUNNING || job.state() == v1::JOB_STATE_UNSPECIFIED) {
      job.set_state(v1::INTERRUPTED);
      job.set_message("the server stopped before the job finished");
      try {
        write_manifest(job);
      } catch (const std::exception&) {
        // Still reported as INTERRUPTED; the next start tries again.
        if (problems) problems->push_back(manifest.string() + ": cannot be rewritten as INTERRUPTED");
      }
    }
    jobs.push_back(std::move(job));
  }
  std::sort(jobs.begin(), jobs.end(), [](const v1::JobInfo& a, const v1::JobInfo& b) {
    return a.created_unix_ms() != b.created_unix_ms() ? a.created_unix_ms() < b.created_unix_ms()
                                                      : a.job_id() < b.job_id();
  });
  return jobs;
}

}  // namespace spectra::service
