// Static files of the live page, confined to their folders.
#include "files.hpp"

#include <fstream>
#include <sstream>

namespace stride::live::detail {
namespace {

namespace fs = std::filesystem;
namespace http = boost::beast::http;

const char* contentType(const fs::path& p) {
  const std::string e = p.extension().string();
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js") return "text/javascript; charset=utf-8";
  if (e == ".css") return "text/css";
  if (e == ".json") return "application/json";
  if (e == ".urdf" || e == ".xml") return "application/xml";
  return "application/octet-stream";
}

/// folder/relative when it stays inside folder (after resolving links), else empty.
fs::path inside(const fs::path& folder, const std::string& relative) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(folder, ec);
  const fs::path p = fs::weakly_canonical(folder / relative, ec);
  if (ec) return {};
  const auto [end, _] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
  return end == root.end() && p != root ? p : fs::path();
}

std::string decoded(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

Response textResponse(const Request& req, http::status status, const std::string& text) {
  Response res{status, req.version()};
  res.set(http::field::content_type, "text/plain; charset=utf-8");
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = text + "\n";
  res.prepare_payload();
  return res;
}

Response fileResponse(const Request& req, const fs::path& page_dir, const fs::path& robot_urdf) {
  if (req.method() != http::verb::get && req.method() != http::verb::head)
    return textResponse(req, http::status::method_not_allowed, "only GET");
  std::string path(req.target());
  path = decoded(path.substr(0, path.find('?')));
  fs::path file;
  if (path == "/") {
    file = page_dir / "index.html";
  } else if (path == "/config.json") {
    Response res = textResponse(req, http::status::ok, "");
    res.set(http::field::content_type, "application/json");
    res.body() = "{\"live\": true, \"run\": \"live\", \"urdf\": \"robot/" + robot_urdf.filename().string() + "\"}";
    res.prepare_payload();
    return res;
  } else if (path.rfind("/robot/", 0) == 0) {
    file = inside(robot_urdf.parent_path(), path.substr(7));
  } else {
    file = inside(page_dir, path.substr(1));
  }
  std::ifstream in(file, std::ios::binary);
  if (file.empty() || !fs::is_regular_file(file) || !in) return textResponse(req, http::status::not_found, "not found: " + path);
  std::ostringstream body;
  body << in.rdbuf();
  Response res{http::status::ok, req.version()};
  res.set(http::field::content_type, contentType(file));
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = body.str();
  res.prepare_payload();
  return res;
}

}  // namespace stride::live::detail
