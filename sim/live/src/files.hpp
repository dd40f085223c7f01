#pragma once
// The page's files over HTTP: index.html, the bundle, config.json, the robot's URDF and its folder.
#include <boost/beast/http.hpp>

#include <filesystem>
#include <string>

namespace stride::live::detail {

using Request = boost::beast::http::request<boost::beast::http::string_body>;
using Response = boost::beast::http::response<boost::beast::http::string_body>;

/// The answer to a GET (or HEAD) of `target` (path and query): 404 for what is not there or lies outside
/// the page's and the robot's folders, 405 for another method.
Response fileResponse(const Request& request, const std::filesystem::path& page_dir,
                      const std::filesystem::path& robot_urdf);

/// A short text answer (403, 404, …).
Response textResponse(const Request& request, boost::beast::http::status status, const std::string& text);

}  // namespace stride::live::detail
