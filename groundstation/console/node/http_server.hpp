// swarm-console's HTTP side (civetweb): the page's static files from the web
// root, and the API
//   GET  /api/state    the full state, one JSON object (console_model.hpp)
//   GET  /api/stream   Server-Sent Events: the full state, then one delta per push
//   POST /api/command  ABORT / RETURN_HOME / LAND (command_request.hpp)
//   GET  /api/plan, POST /api/plan, POST /api/pois/load   the mission editor
//                      (mission_editor.hpp; 404 without --scenario)
//   POST /api/dispatch fly the editor's plan (command_request.hpp, dispatcher.hpp)
// Every /api request passes the token check (access.hpp) when a token is
// configured. Civetweb runs each request on one of its worker threads; the
// state comes from the StateChannel, commands go out through `sender`.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "command_sender.hpp"
#include "dispatcher.hpp"
#include "swarm/console/mission_editor.hpp"
#include "swarm/console/params.hpp"
#include "swarm/console/state_channel.hpp"

struct mg_context;
struct mg_connection;

namespace swarm::console {

using CommandSender =
    std::function<groundstation::CommandSendResult(const groundstation::CommandSendOptions&)>;

class HttpServer {
 public:
  // Throws std::runtime_error when the server cannot listen (address in use,
  // bad address). `editor` and `dispatcher` may be null (no scenario: no
  // planning, no dispatch); they outlive the server.
  HttpServer(const ConsoleParams& params, uint32_t domain_id, StateChannel& channel,
             CommandSender sender, MissionEditor* editor, Dispatcher* dispatcher);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // The port listened on (the chosen one when params.port is 0).
  int port() const { return port_; }

 private:
  static int handle_state(mg_connection* conn, void* self);
  static int handle_stream(mg_connection* conn, void* self);
  static int handle_command(mg_connection* conn, void* self);
  static int handle_plan(mg_connection* conn, void* self);
  static int handle_load(mg_connection* conn, void* self);
  // The editor's answer to a GET (state) or a POST (`load`: a POI file,
  // else an edited POI set); one request at a time.
  int edit(mg_connection* conn, bool load);
  static int handle_dispatch(mg_connection* conn, void* self);
  int dispatch(mg_connection* conn);
  // Sends the 401/403 answer and returns false when the token check fails.
  bool authorized(mg_connection* conn) const;
  int stream(mg_connection* conn);
  int command(mg_connection* conn);

  ConsoleParams params_;
  uint32_t domain_id_;
  StateChannel& channel_;
  CommandSender sender_;
  std::atomic<int> streams_{0};
  std::mutex command_mutex_;              // one command at a time
  std::optional<uint32_t> own_last_seq_;  // guarded by command_mutex_
  MissionEditor* editor_;
  Dispatcher* dispatcher_;
  std::mutex editor_mutex_;  // one editor request at a time (planning takes a while)
  mg_context* ctx_ = nullptr;
  int port_ = 0;
};

}  // namespace swarm::console
