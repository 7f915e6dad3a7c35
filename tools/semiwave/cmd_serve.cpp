// `semiwave serve DIR [--port N] [--host H] [--open PATH]`: a static file server for the
// viewer page (tools/viewer). GET and HEAD of files under DIR, with the MIME types a browser
// needs to stream a module: application/wasm for compileStreaming, text/javascript for ES
// modules; single byte ranges (`Range: bytes=a-b`, `a-`, `-n`: 206 Partial Content), which a
// region client fetches by. One connection at a time, Connection: close, no directory
// listings, no path outside DIR. For local use only: it binds 127.0.0.1 unless told otherwise.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

namespace fs = std::filesystem;

struct ServeOptions {
  std::string dir;
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string open_path;
};

const char* mime_type(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".wasm") return "application/wasm";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  return "application/octet-stream";  // .swv, .drc, .glb
}

// %XX decoding of the request path; false on a malformed escape.
bool percent_decode(const std::string& in, std::string* out) {
  out->clear();
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out->push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const std::string hex = in.substr(i + 1, 2);
    char* end = nullptr;
    const long v = std::strtol(hex.c_str(), &end, 16);
    if (end != hex.c_str() + 2 || v == 0) return false;
    out->push_back(static_cast<char>(v));
    i += 2;
  }
  return true;
}

void send_all(int fd, const std::string& data) {
  size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<size_t>(n);
  }
}

void send_status(int fd, int code, const char* reason) {
  const std::string body = std::to_string(code) + " " + reason + "\n";
  send_all(fd, "HTTP/1.1 " + std::to_string(code) + " " + reason +
                   "\r\nContent-Type: text/plain\r\nContent-Length: " +
                   std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body);
}

// The value of header `name` (case-insensitive) in `request`, or empty.
std::string header_value(const std::string& request, const std::string& name) {
  std::istringstream lines(request);
  std::string line;
  std::getline(lines, line);  // the request line
  while (std::getline(lines, line) && line != "\r") {
    const size_t colon = line.find(':');
    if (colon != name.size()) continue;
    bool same = true;
    for (size_t i = 0; i < colon && same; ++i) {
      same = std::tolower(static_cast<unsigned char>(line[i])) ==
             std::tolower(static_cast<unsigned char>(name[i]));
    }
    if (!same) continue;
    std::string value = line.substr(colon + 1);
    const size_t first = value.find_first_not_of(" \t");
    const size_t last = value.find_last_not_of(" \t\r");
    return first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
  }
  return {};
}

enum class RangeKind { kWhole, kPart, kUnsatisfiable };

// A single `bytes=` range of a body of `size` bytes as [*begin, *end). Anything but one
// well-formed range (several, other units) is served whole, as RFC 9110 allows.
RangeKind byte_range(const std::string& value, size_t size, size_t* begin, size_t* end) {
  const std::string prefix = "bytes=";
  if (value.compare(0, prefix.size(), prefix) != 0) return RangeKind::kWhole;
  const std::string spec = value.substr(prefix.size());
  const size_t dash = spec.find('-');
  if (dash == std::string::npos || spec.find(',') != std::string::npos) return RangeKind::kWhole;
  const std::string a = spec.substr(0, dash), b = spec.substr(dash + 1);
  auto number = [](const std::string& s, size_t* out) {
    if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    *out = static_cast<size_t>(std::stoull(s));
    return true;
  };
  size_t first = 0, last = 0;
  if (a.empty()) {  // the last n bytes
    if (!number(b, &last)) return RangeKind::kWhole;
    if (last == 0) return RangeKind::kUnsatisfiable;
    *begin = size - std::min(size, last);
    *end = size;
    return RangeKind::kPart;
  }
  if (!number(a, &first)) return RangeKind::kWhole;
  if (!b.empty() && (!number(b, &last) || last < first)) return RangeKind::kWhole;
  if (first >= size) return RangeKind::kUnsatisfiable;
  *begin = first;
  *end = b.empty() ? size : std::min(size, last + 1);
  return RangeKind::kPart;
}

// The file under `root` a request path names, or an empty path if there is none.
fs::path resolve(const fs::path& root, const std::string& target) {
  std::string path = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  if (!percent_decode(path, &decoded) || decoded.empty() || decoded[0] != '/') return {};
  fs::path file = fs::weakly_canonical(root / decoded.substr(1));
  std::error_code ec;
  if (fs::is_directory(file, ec)) file /= "index.html";
  const std::string r = root.string(), f = file.string();
  if (f.compare(0, r.size(), r) != 0 || (f.size() > r.size() && f[r.size()] != '/')) return {};
  return fs::is_regular_file(file, ec) ? file : fs::path{};
}

void handle(int fd, const fs::path& root) {
  std::string request;
  char buffer[4096];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 65536) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return;
    request.append(buffer, static_cast<size_t>(n));
  }
  std::istringstream line(request.substr(0, request.find("\r\n")));
  std::string method, target;
  line >> method >> target;
  if (method != "GET" && method != "HEAD") return send_status(fd, 405, "Method Not Allowed");
  const fs::path file = resolve(root, target);
  if (file.empty()) return send_status(fd, 404, "Not Found");
  std::ifstream in(file, std::ios::binary);
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return send_status(fd, 500, "Internal Server Error");
  size_t begin = 0, end = body.size();
  const RangeKind range = byte_range(header_value(request, "Range"), body.size(), &begin, &end);
  const std::string common = std::string("Content-Type: ") + mime_type(file) +
                             "\r\nAccept-Ranges: bytes\r\nCache-Control: no-store\r\n"
                             "Connection: close\r\n";
  if (range == RangeKind::kUnsatisfiable) {
    return send_all(fd, "HTTP/1.1 416 Range Not Satisfiable\r\n" + common +
                            "Content-Range: bytes */" + std::to_string(body.size()) +
                            "\r\nContent-Length: 0\r\n\r\n");
  }
  std::string head = range == RangeKind::kPart
                         ? "HTTP/1.1 206 Partial Content\r\n" + common + "Content-Range: bytes " +
                               std::to_string(begin) + "-" + std::to_string(end - 1) + "/" +
                               std::to_string(body.size()) + "\r\n"
                         : "HTTP/1.1 200 OK\r\n" + common;
  send_all(fd, head + "Content-Length: " + std::to_string(end - begin) + "\r\n\r\n");
  if (method == "GET") send_all(fd, body.substr(begin, end - begin));
}

int run_serve(const ServeOptions& options) {
  std::error_code ec;
  const fs::path root = fs::canonical(options.dir, ec);
  if (ec || !fs::is_directory(root)) {
    std::cerr << "semiwave: error: " << options.dir << " is not a directory\n";
    return 1;
  }
  const int server = ::socket(AF_INET, SOCK_STREAM, 0);
  const int on = 1;
  ::setsockopt(server, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(options.port));
  if (server < 0 || ::inet_pton(AF_INET, options.host.c_str(), &address.sin_addr) != 1 ||
      ::bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(server, 16) != 0) {
    std::cerr << "semiwave: error: cannot listen on " << options.host << ":" << options.port
              << "\n";
    return 1;
  }
  socklen_t length = sizeof address;
  ::getsockname(server, reinterpret_cast<sockaddr*>(&address), &length);
  std::string path = options.open_path;
  if (!path.empty() && path[0] != '/') path = "/" + path;
  std::cout << "semiwave serve: " << root.string() << " at http://" << options.host << ":"
            << ntohs(address.sin_port) << (path.empty() ? "/" : path) << std::endl;
  ::signal(SIGPIPE, SIG_IGN);
  for (;;) {
    const int client = ::accept(server, nullptr, nullptr);
    if (client < 0) continue;
    handle(client, root);
    ::close(client);
  }
}

void setup_serve(CLI::App& app) {
  auto options = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "Serve a folder over HTTP (the viewer page)");
  cmd->add_option("DIR", options->dir, "the folder to serve")->required();
  cmd->add_option("--port", options->port, "TCP port (0: any free one; default 8080)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--host", options->host, "IPv4 address to bind (default 127.0.0.1)");
  cmd->add_option("--open", options->open_path,
                  "path (and query) to print in the URL, e.g. 'index.html?url=bunny.swv'");
  cmd->footer(
      "Prints the URL, then serves until interrupted. GET and HEAD only; .wasm is served as "
      "application/wasm and .js as text/javascript, as browsers require.");
  cmd->callback([options]() { exit_code() = run_serve(*options); });
}

SEMIWAVE_REGISTER_COMMAND("serve", setup_serve);

}  // namespace
}  // namespace semiwave::cli
