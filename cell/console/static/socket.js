// A websocket that stays open: it pings, notices a silent link, reconnects with backoff and
// gives up only when the server refuses the token. Subclasses say what the messages mean.
//
// Handlers: onLink(state, attempt, detail) and onUnauthorized(reason); a subclass adds its own.

const PING_EVERY_MS = 5000;
const CLOSE_UNAUTHORIZED = 4401;
const CLOSE_SILENT = 4000;

export class ReconnectingSocket {
  // path: the socket's route; backoffMs: the delay before each retry, the last one repeating;
  // silenceLimitMs: how long without a message before the link counts as dead.
  constructor(token, handlers, { path, backoffMs, silenceLimitMs }) {
    this.token = token;
    this.handlers = handlers;
    this.path = path;
    this.backoffMs = backoffMs;
    this.silenceLimitMs = silenceLimitMs;
    this.socket = null;
    this.attempt = 0;
    this.stopped = false;
    this.lastHeard = 0;
    this.timer = null;
    this.pinger = null;
  }

  // The query; a subclass adds what its route needs to resume.
  params() {
    return new URLSearchParams({ token: this.token });
  }

  url() {
    const scheme = location.protocol === "https:" ? "wss:" : "ws:";
    return `${scheme}//${location.host}${this.path}?${this.params()}`;
  }

  start() {
    this.stopped = false;
    this.open();
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    clearInterval(this.pinger);
    if (this.socket) this.socket.close(1000, "signed out");
    this.socket = null;
  }

  open() {
    const socket = new WebSocket(this.url());
    this.socket = socket;
    socket.onopen = () => this.opened(socket);
    socket.onmessage = (message) => this.receive(socket, message);
    socket.onclose = (event) => this.closed(socket, event);
    socket.onerror = () => {};
  }

  // Called when the socket opens; a subclass that needs no greeting starts watching here.
  opened(_socket) {}

  // Called with each parsed message of the current socket.
  message(_socket, _msg) {}

  receive(socket, message) {
    if (socket !== this.socket) return;
    this.lastHeard = performance.now();
    let msg;
    try {
      msg = JSON.parse(message.data);
    } catch {
      return;
    }
    this.message(socket, msg);
  }

  // A silently dead link (no FIN, no RST) shows no close event; a ping that gets no answer does.
  watch(socket) {
    this.lastHeard = performance.now();
    clearInterval(this.pinger);
    this.pinger = setInterval(() => {
      if (socket !== this.socket) return;
      if (performance.now() - this.lastHeard > this.silenceLimitMs) {
        socket.close(CLOSE_SILENT, "no answer to ping");
        this.closed(socket, { code: CLOSE_SILENT, reason: "no answer to ping" });
        return;
      }
      if (socket.readyState === WebSocket.OPEN) {
        socket.send(JSON.stringify({ type: "ping", ref: "keepalive" }));
      }
    }, PING_EVERY_MS);
  }

  closed(socket, event) {
    if (socket !== this.socket) return;
    this.socket = null;
    clearInterval(this.pinger);
    if (this.stopped) return;
    if (event.code === CLOSE_UNAUTHORIZED) {
      this.stopped = true;
      this.handlers.onUnauthorized(event.reason || "the token is not valid");
      return;
    }
    this.handlers.onLink("lost", this.attempt, event.reason || `code ${event.code}`);
    const delay = this.backoffMs[Math.min(this.attempt, this.backoffMs.length - 1)];
    this.attempt += 1;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      if (!this.stopped) this.open();
    }, delay);
  }
}
