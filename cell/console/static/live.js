// The cell's telemetry: /api/v1/cell/live sends `cell` (devices, pose, gripper, fixture) and
// `frame` (a new camera frame or overlay) messages, each the latest state of its kind.
//
// They carry no seq and there is nothing to catch up: every (re)connect starts with the
// current state of each kind, so this feed just reconnects. Job events are the Stream's.

import { ReconnectingSocket } from "./socket.js";

const SILENCE_LIMIT_MS = 12000;
const BACKOFF_MS = [250, 500, 1000, 2000, 4000];

export class CellFeed extends ReconnectingSocket {
  constructor(token, handlers) {
    super(token, handlers, {
      path: "/api/v1/cell/live",
      backoffMs: BACKOFF_MS,
      silenceLimitMs: SILENCE_LIMIT_MS,
    });
  }

  // No greeting on this route: the open socket is watched at once.
  opened(socket) {
    this.watch(socket);
  }

  message(_socket, msg) {
    this.attempt = 0;
    if (msg.type === "cell") this.handlers.onCell(msg);
    else if (msg.type === "frame") this.handlers.onFrame(msg);
    this.handlers.onLink("live", 0);
  }
}
