// Downloads the Zenodo record of the paper's measurements into a cache directory, with checksums.
#include <CLI/CLI.hpp>
#include <iostream>

#include "ballast/data/fetcher.h"

int main(int argc, char** argv) {
  CLI::App app{"Fetch a Zenodo record's files into a cache, checking size and MD5 (default: the "
               "measurements of Suhr, Marschnig & Six 2018, record 1423742). A second run with a "
               "complete cache sends no request."};
  ballast::data::FetchOptions o;
  std::string cache = "data/zenodo";
  app.add_option("--base-url", o.location.base_url, "Zenodo server")->capture_default_str();
  app.add_option("--record", o.location.record_id, "record id")->capture_default_str();
  app.add_option("--cache", cache, "directory for the files, record JSON and MANIFEST.md5")->capture_default_str();
  app.add_option("--attempts", o.max_attempts, "attempts per URL for 429, 5xx and broken transfers")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--connect-timeout", o.http.connect_timeout_s, "seconds")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--offline", o.offline, "use the cache only; fail if it is incomplete");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress bars");
  CLI11_PARSE(app, argc, argv);
  while (!o.location.base_url.empty() && o.location.base_url.back() == '/') o.location.base_url.pop_back();
  o.cache_dir = cache;
  o.log = quiet ? nullptr : &std::cerr;
  try {
    const auto result = ballast::data::fetch_record(o);
    for (const auto& f : result.files) std::cout << f.md5 << "  " << f.path.string() << "\n";
    std::cerr << "zenodo-fetch: " << result.files.size() << " files " << (result.from_cache ? "from the cache" : "downloaded")
              << "; record document " << result.record_json.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "zenodo-fetch: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
