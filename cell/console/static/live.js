// The cell's telemetry: /api/v1/cell/live sends `cell` (devices, pose, gripper, fixture) and
// `frame` (a new camera frame or overlay) messages, each the latest state of its kind.
//
// They carry no seq and there is nothing to catch up: every (re)connect starts with the
// current state of each kind, so this feed just reconnects. Job events are the Stream's.

const PING_EVERY_MS = 5000;
const SILENCE_LIMIT_MS = 12000;
const BACKOFF_MS = [250, 500, 1000, 2000, 4000];
const CLOSE_UNAUTHORIZED = 4401;

export class CellFeed {
  constructor(token, handlers) {
    this.token = token;
    this.handlers = handlers;
    this.socket = null;
    this.attempt = 0;
    this.stopped = false;
    this.lastHeard = 0;
    this.timer = null;
    this.pinger = null;
  }

  url() {
    const scheme = location.protocol === "https:" ? "wss:" : "ws:";
    return `${scheme}//${location.host}/api/v1/cell/live?${new URLSearchParams({ token: this.token })}`;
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
    socket.onopen = () => this.watch(socket);
    socket.onmessage = (message) => this.receive(socket, message);
    socket.onclose = (event) => this.closed(socket, event);
    socket.onerror = () => {};
  }

  receive(socket, message) {
    if (socket !== this.socket) return;
    this.lastHeard = performance.now();
    let msg;
    try {
      msg = JSON.parse(message.data);
    } catch {
      return;
    }
    this.attempt = 0;
    if (msg.type === "cell") this.handlers.onCell(msg);
    else if (msg.type === "frame") this.handlers.onFrame(msg);
    this.handlers.onLink("live");
  }

  // The server answers pings, so a link that died silently is noticed and reopened.
  watch(socket) {
    this.lastHeard = performance.now();
    clearInterval(this.pinger);
    this.pinger = setInterval(() => {
      if (socket !== this.socket) return;
      if (performance.now() - this.lastHeard > SILENCE_LIMIT_MS) {
        socket.close(4000, "no answer to ping");
        this.closed(socket, { code: 4000 });
        return;
      }
      if (socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify({ type: "ping" }));
    }, PING_EVERY_MS);
  }

  closed(socket, event) {
    if (socket !== this.socket) return;
    this.socket = null;
    clearInterval(this.pinger);
    if (this.stopped) return;
    if (event.code === CLOSE_UNAUTHORIZED) {
      this.stopped = true;
      this.handlers.onUnauthorized();
      return;
    }
    this.handlers.onLink("lost");
    const delay = BACKOFF_MS[Math.min(this.attempt, BACKOFF_MS.length - 1)];
    this.attempt += 1;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      if (!this.stopped) this.open();
    }, delay);
  }
}
