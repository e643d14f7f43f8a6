// The web monitor's small shared helpers (web_context.h).
#include <charconv>
#include <nlohmann/json.hpp>

#include "server/http/web_context.h"

namespace seaprop::server::web {

int http_status(const Status& s) {
  switch (s.code()) {
    case StatusCode::kOk:
      return 200;
    case StatusCode::kInvalidArgument:
    case StatusCode::kOutOfRange:
      return 400;
    case StatusCode::kUnauthenticated:
      return 401;
    case StatusCode::kPermissionDenied:
      return 403;
    case StatusCode::kNotFound:
      return 404;
    case StatusCode::kAlreadyExists:
    case StatusCode::kFailedPrecondition:
    case StatusCode::kAborted:
      return 409;
    case StatusCode::kResourceExhausted:
      return 429;
    case StatusCode::kUnavailable:
      return 503;
    case StatusCode::kDataLoss:
    case StatusCode::kInternal:
      return 500;
  }
  return 500;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string url_encode(std::string_view text) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char ch : text) {
    if (std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.' || ch == '~' || ch == '/') {
      out += static_cast<char>(ch);
    } else {
      out += '%';
      out += hex[ch >> 4];
      out += hex[ch & 15];
    }
  }
  return out;
}

void send_error_json(httplib::Response& res, const Status& status) {
  res.status = http_status(status);
  nlohmann::json body = {{"error", status.message()}, {"status", res.status}};
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

std::string page_html(const std::string& title, const std::string& body, const std::string& scripts) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" +
         html_escape(title) +
         "</title><link rel=\"stylesheet\" href=\"/static/style.css\"></head>\n"
         "<body><header><a class=\"brand\" href=\"/runs\">seaprop</a> <a href=\"/runs\">runs</a>"
         "<form class=\"logout\" method=\"post\" action=\"/logout\"><button>log out</button></form></header>\n"
         "<main>" +
         body + "</main>\n" + scripts + "</body></html>\n";
}

Result<int64_t> parse_id(const std::string& text, const std::string& what) {
  int64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id <= 0) {
    return Status::invalid_argument(what + ": must be a positive integer, got '" + text + "'");
  }
  return id;
}

}  // namespace seaprop::server::web
