#include "http_server.hpp"

#include <civetweb.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "swarm/console/access.hpp"
#include "swarm/console/command_request.hpp"

namespace swarm::console {
namespace {

// Longest wait of an event stream for a new state before it checks whether
// the server is stopping.
constexpr std::chrono::milliseconds kStreamWaitSlice{1000};
// Worker threads besides the event streams: state and command requests and
// the static files.
constexpr int kSpareWorkerThreads = 4;
// ms: a peer that accepts no data for this long is dropped.
constexpr const char* kRequestTimeoutMs = "10000";

void send_json(mg_connection* conn, int status, const std::string& body) {
  mg_response_header_start(conn, status);
  mg_response_header_add(conn, "Content-Type", "application/json", -1);
  mg_response_header_add(conn, "Cache-Control", "no-store", -1);
  mg_response_header_add(conn, "Content-Length", std::to_string(body.size()).c_str(), -1);
  mg_response_header_send(conn);
  mg_write(conn, body.data(), body.size());
}

void send_error(mg_connection* conn, int status, const std::string& reason) {
  send_json(conn, status, nlohmann::json{{"ok", false}, {"error", reason}}.dump());
}

bool is_method(mg_connection* conn, const char* method) {
  return std::strcmp(mg_get_request_info(conn)->request_method, method) == 0;
}

// The request body, up to `limit` bytes; nullopt (with the 411/413 answer
// sent) when it has no length or a longer one.
std::optional<std::string> read_body(mg_connection* conn, size_t limit) {
  const long long length = mg_get_request_info(conn)->content_length;
  if (length < 0 || length > static_cast<long long>(limit)) {
    send_error(conn, length < 0 ? 411 : 413,
               "the body needs a Content-Length of at most " + std::to_string(limit) + " bytes");
    return std::nullopt;
  }
  std::string body(static_cast<size_t>(length), '\0');
  size_t got = 0;
  while (got < body.size()) {
    const int n = mg_read(conn, body.data() + got, body.size() - got);
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  body.resize(got);
  return body;
}

int log_message(const mg_connection*, const char* message) {
  std::fprintf(stderr, "swarm-console: http: %s\n", message);
  return 1;
}

}  // namespace

HttpServer::HttpServer(const ConsoleParams& params, uint32_t domain_id, StateChannel& channel,
                       CommandSender sender, MissionEditor* editor, Dispatcher* dispatcher)
    : params_(params),
      domain_id_(domain_id),
      channel_(channel),
      sender_(std::move(sender)),
      editor_(editor),
      dispatcher_(dispatcher) {
  const std::string listen = params.bind_address + ":" + std::to_string(params.port);
  const std::string threads = std::to_string(params.max_stream_clients + kSpareWorkerThreads);
  const char* options[] = {"listening_ports",          listen.c_str(), "document_root",
                           params.web_root.c_str(),    "num_threads",  threads.c_str(),
                           "enable_directory_listing", "no",           "request_timeout_ms",
                           kRequestTimeoutMs,          nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = log_message;
  mg_init_library(0);
  ctx_ = mg_start(&callbacks, this, options);
  if (!ctx_) {
    mg_exit_library();
    throw std::runtime_error("cannot listen on " + listen + " (address in use or not local?)");
  }
  mg_server_port ports[1]{};
  if (mg_get_server_ports(ctx_, 1, ports) < 1) {
    mg_stop(ctx_);
    mg_exit_library();
    throw std::runtime_error("no listening port after start on " + listen);
  }
  port_ = ports[0].port;
  mg_set_request_handler(ctx_, "/api/state$", &HttpServer::handle_state, this);
  mg_set_request_handler(ctx_, "/api/stream$", &HttpServer::handle_stream, this);
  mg_set_request_handler(ctx_, "/api/command$", &HttpServer::handle_command, this);
  mg_set_request_handler(ctx_, "/api/plan$", &HttpServer::handle_plan, this);
  mg_set_request_handler(ctx_, "/api/pois/load$", &HttpServer::handle_load, this);
  mg_set_request_handler(ctx_, "/api/dispatch$", &HttpServer::handle_dispatch, this);
}

HttpServer::~HttpServer() {
  // Event streams end at their next wait once the channel is closed;
  // mg_stop joins the worker threads.
  channel_.close();
  mg_stop(ctx_);
  mg_exit_library();
}

bool HttpServer::authorized(mg_connection* conn) const {
  const mg_request_info* info = mg_get_request_info(conn);
  const Access a =
      check_access(params_.access_token,
                   request_token(mg_get_header(conn, "Authorization"), info->query_string));
  if (a == Access::kAllowed) return true;
  send_error(conn, a == Access::kMissingToken ? 401 : 403, to_string(a));
  return false;
}

int HttpServer::handle_state(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "GET")) {
    send_error(conn, 405, "use GET");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  const StateMessage m = s->channel_.latest();
  if (m.version == 0) {
    send_error(conn, 503, "no state yet");
    return 503;
  }
  send_json(conn, 200, m.full);
  return 200;
}

int HttpServer::handle_stream(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "GET")) {
    send_error(conn, 405, "use GET");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  return s->stream(conn);
}

int HttpServer::stream(mg_connection* conn) {
  if (streams_.fetch_add(1) >= params_.max_stream_clients) {
    streams_.fetch_sub(1);
    send_error(conn, 503, "too many event streams (max_stream_clients)");
    return 503;
  }
  mg_response_header_start(conn, 200);
  mg_response_header_add(conn, "Content-Type", "text/event-stream", -1);
  mg_response_header_add(conn, "Cache-Control", "no-store", -1);
  mg_response_header_send(conn);
  uint64_t sent = 0;
  while (!channel_.closed()) {
    const std::optional<StateMessage> m = channel_.wait_newer(sent, kStreamWaitSlice);
    if (!m) continue;
    // The delta extends exactly the previous version; after a gap the page
    // needs the whole state again.
    const std::string& body = (sent != 0 && m->version == sent + 1) ? m->delta : m->full;
    const std::string event = "data: " + body + "\n\n";
    if (mg_write(conn, event.data(), event.size()) <= 0) break;  // the page went away
    sent = m->version;
  }
  streams_.fetch_sub(1);
  return 200;
}

int HttpServer::handle_command(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "POST")) {
    send_error(conn, 405, "use POST");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  return s->command(conn);
}

int HttpServer::command(mg_connection* conn) {
  const std::optional<std::string> body = read_body(conn, kMaxCommandBodyBytes);
  if (!body) return 413;
  const CommandContext ctx = channel_.command_context();
  const auto parsed = parse_command_request(*body, ctx.mission_id);
  if (const auto* refusal = std::get_if<CommandRefusal>(&parsed)) {
    send_error(conn, refusal->http_status, refusal->reason);
    return refusal->http_status;
  }
  const CommandRequest& request = std::get<CommandRequest>(parsed);
  std::unique_lock lock(command_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    send_error(conn, 409, "another command is being sent");
    return 409;
  }
  groundstation::CommandSendOptions o;
  o.command = request.command;
  o.mission_id = request.mission_id;
  o.domain_id = domain_id_;
  o.margin_s = params_.command_margin_s;
  o.wait_s = params_.command_wait_s;
  o.seq = next_command_seq(ctx.newest_seen_seq, own_last_seq_);
  const char* remote = mg_get_request_info(conn)->remote_addr;
  groundstation::CommandSendResult r;
  try {
    r = sender_(o);
  } catch (const std::exception& e) {
    r.delivered = false;
    r.message = std::string("DDS error: ") + e.what();
  }
  if (r.delivered) own_last_seq_ = o.seq;
  channel_.add_note(std::string(to_string(request.command)) + " from " + remote + ": " + r.message);
  const int status = r.delivered ? 200 : 502;
  send_json(conn, status,
            nlohmann::json{{"ok", r.delivered},
                           {"message", r.message},
                           {"command", to_string(request.command)},
                           {"mission_id", request.mission_id},
                           {"seq", o.seq},
                           {"effective_time_s", r.effective_time},
                           {"matched_readers", r.matched_readers}}
                .dump());
  return status;
}

int HttpServer::handle_plan(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "GET") && !is_method(conn, "POST")) {
    send_error(conn, 405, "use GET or POST");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  return s->edit(conn, false);
}

int HttpServer::handle_load(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "POST")) {
    send_error(conn, 405, "use POST");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  return s->edit(conn, true);
}

int HttpServer::edit(mg_connection* conn, bool load) {
  if (!editor_) {
    send_error(conn, 404, "no mission to plan: start swarm-console with --scenario");
    return 404;
  }
  const bool post = is_method(conn, "POST");
  std::optional<std::string> body;
  if (post) {
    body = read_body(conn, kMaxPlanBodyBytes);
    if (!body) return 413;
  }
  std::unique_lock lock(editor_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    send_error(conn, 409, "a plan is being computed; try again when it is done");
    return 409;
  }
  if (!post) {
    send_json(conn, 200, editor_->state_json().dump());
    return 200;
  }
  const EditorAnswer a = load ? editor_->load_file(*body) : editor_->plan(*body);
  const char* remote = mg_get_request_info(conn)->remote_addr;
  channel_.add_note(std::string(load ? "POI file" : "POI edit") + " from " + remote + ": " +
                    (a.body.value("ok", false)
                         ? "planned, version " + std::to_string(a.body.value("version", 0))
                         : "refused: " + a.body.value("error", std::string())));
  send_json(conn, a.http_status, a.body.dump());
  return a.http_status;
}

int HttpServer::handle_dispatch(mg_connection* conn, void* self) {
  auto* s = static_cast<HttpServer*>(self);
  if (!is_method(conn, "POST")) {
    send_error(conn, 405, "use POST");
    return 405;
  }
  if (!s->authorized(conn)) return 401;
  return s->dispatch(conn);
}

int HttpServer::dispatch(mg_connection* conn) {
  if (!editor_ || !dispatcher_) {
    send_error(conn, 404, "no mission to dispatch: start swarm-console with --scenario");
    return 404;
  }
  const std::optional<std::string> body = read_body(conn, kMaxCommandBodyBytes);
  if (!body) return 413;
  std::unique_lock lock(editor_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    send_error(conn, 409, "a plan is being computed; dispatch when it is done");
    return 409;
  }
  const auto parsed = parse_dispatch_request(*body, editor_->version());
  if (const auto* refusal = std::get_if<CommandRefusal>(&parsed)) {
    send_error(conn, refusal->http_status, refusal->reason);
    return refusal->http_status;
  }
  groundstation::MissionConfig mission = editor_->mission();
  mission.mission_id =
      dispatch_mission_id(mission.mission_id, channel_.command_context().mission_id);
  const uint32_t id = mission.mission_id;
  if (const std::string why = dispatcher_->start(std::move(mission), *editor_->route());
      !why.empty()) {
    send_error(conn, 409, why);
    return 409;
  }
  editor_->note_dispatched(id);
  const char* remote = mg_get_request_info(conn)->remote_addr;
  channel_.add_note("dispatch of plan " + std::to_string(editor_->version()) + " as mission " +
                    std::to_string(id) + " from " + remote);
  send_json(conn, 202,
            nlohmann::json{{"ok", true},
                           {"mission_id", id},
                           {"plan_version", editor_->version()},
                           {"message", "mission " + std::to_string(id) +
                                           " is being published; EXECUTE follows once every "
                                           "agent holds it"}}
                .dump());
  return 202;
}

}  // namespace swarm::console
