// The live event stream: /api/v1/ws with a snapshot first, then {type, seq, ts, data}.
//
// The stream remembers the last seq it handed on. After a drop it reconnects with
// ?last_seq=N, so the server replays everything after N before the live events; anything
// at or below N is a duplicate and is dropped here, which makes the log gap-free and
// duplicate-free across any number of reconnects. Events the snapshot already reflects
// (seq <= snapshot seq) are flagged `replay` so the page logs them without re-applying
// old state on top of the newer snapshot.

import { ReconnectingSocket } from "./socket.js";

const SILENCE_LIMIT_MS = 10000;
const BACKOFF_MS = [0, 250, 500, 1000, 2000, 4000];

export class Stream extends ReconnectingSocket {
  constructor(token, handlers) {
    super(token, handlers, {
      path: "/api/v1/ws",
      backoffMs: BACKOFF_MS,
      silenceLimitMs: SILENCE_LIMIT_MS,
    });
    this.lastSeq = null;
    this.snapshotSeq = 0;
  }

  params() {
    const params = super.params();
    if (this.lastSeq !== null) params.set("last_seq", String(this.lastSeq));
    return params;
  }

  open() {
    this.handlers.onLink(this.attempt === 0 ? "connecting" : "reconnecting", this.attempt);
    super.open();
  }

  message(socket, msg) {
    if (msg.type === "snapshot") {
      // A server whose history is behind ours (a new database) cannot replay: start afresh.
      if (this.lastSeq !== null && msg.seq < this.lastSeq) this.lastSeq = null;
      const resumed = this.lastSeq !== null;
      this.snapshotSeq = msg.seq;
      if (!resumed) this.lastSeq = msg.seq;
      this.attempt = 0;
      // The link counts as up, and is watched, from the snapshot on.
      this.watch(socket);
      this.handlers.onSnapshot(msg, resumed);
      this.handlers.onLink("live", 0);
      return;
    }
    if (msg.seq === null || msg.seq === undefined) return;
    if (this.lastSeq !== null && msg.seq <= this.lastSeq) return;
    this.lastSeq = msg.seq;
    this.handlers.onEvent(msg, msg.seq <= this.snapshotSeq);
  }
}
