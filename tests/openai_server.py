"""A small OpenAI-compatible chat-completions server for the tests (standard library only).

It listens on a free loopback port and answers ``POST /v1/chat/completions`` from a *script*:
each entry answers one request, in order, and is either a reply's text, a dict
(``{"content": ...}``, ``{"status": 429 | 500 | ...}``, ``{"delay": seconds, "content": ...}``,
``{"broken": True}`` for a body that is not JSON, ``{"no_choices": True}`` for ``"choices": []``,
``{"content": None}`` for a message without content, ``{"finish": "length", "content": ...}`` for a
reply cut off at max_tokens), or a function of the request's JSON body
returning one of those (for conversations whose order the test does not fix). Every request is
recorded (path, headers, body, arrival time), answered or not.
"""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from collections.abc import Callable


class ChatServer:
    def __init__(self, script: list[Any] | Callable[[dict], Any] | None = None):
        self.script: list[Any] | Callable[[dict], Any] = script if script is not None else []
        self.requests: list[dict] = []
        self.errors: list[str] = []  # what the script raised (a test asserts there is none)
        self._lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args):  # quiet
                pass

            def do_POST(self):
                n = int(self.headers.get("Content-Length") or 0)
                raw = self.rfile.read(n)
                try:
                    body = json.loads(raw or b"{}")
                except json.JSONDecodeError:
                    body = {"_raw": raw.decode(errors="replace")}
                with server._lock:
                    server.requests.append({"path": self.path, "headers": dict(self.headers), "body": body,
                                            "time": time.monotonic()})
                    try:
                        entry = server._next(body)
                    except Exception as e:  # the test's script failed: say so to the client and the test
                        server.errors.append(f"{type(e).__name__}: {e}")
                        entry = {"status": 500, "content": f"the test script failed: {e}"}
                server._answer(self, body, entry)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.port = self.httpd.server_address[1]
        self.base_url = f"http://127.0.0.1:{self.port}/v1"
        self._thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    # -- life cycle ------------------------------------------------------------------

    def __enter__(self) -> ChatServer:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()

    # -- answering -------------------------------------------------------------------

    def _next(self, body: dict) -> Any:
        if callable(self.script):
            return self.script(body)
        if not self.script:
            return {"status": 500, "content": "the test script has no reply left"}
        return self.script.pop(0)

    def _answer(self, handler: BaseHTTPRequestHandler, body: dict, entry: Any) -> None:
        if callable(entry):
            entry = entry(body)
        if isinstance(entry, str):
            entry = {"content": entry}
        if entry.get("delay"):
            time.sleep(float(entry["delay"]))
        status = int(entry.get("status", 200))
        if entry.get("broken"):
            payload = b'{"id": "chatcmpl-broken", "choices": [{"message": '
        elif status != 200:
            payload = json.dumps({"error": {"message": entry.get("content") or f"status {status}",
                                            "type": "server_error", "code": status}}).encode()
        else:
            content = entry.get("content")
            prompt = sum(len(str(m.get("content", ""))) for m in body.get("messages", [])) // 4
            done = len(content or "") // 4
            choices = [] if entry.get("no_choices") else [
                {"index": 0, "message": {"role": "assistant", "content": content},
                 "finish_reason": entry.get("finish", "stop")}]
            payload = json.dumps({
                "id": f"chatcmpl-{len(self.requests)}", "object": "chat.completion", "created": int(time.time()),
                "model": body.get("model", ""), "choices": choices,
                "usage": {"prompt_tokens": prompt, "completion_tokens": done,
                          "total_tokens": prompt + done}}).encode()
        try:
            handler.send_response(status)
            handler.send_header("Content-Type", "application/json")
            handler.send_header("Content-Length", str(len(payload)))
            if status == 429:
                handler.send_header("Retry-After", "0")
            handler.end_headers()
            handler.wfile.write(payload)
        except (BrokenPipeError, ConnectionResetError):  # the client gave up (a timeout)
            pass

    # -- what was received -----------------------------------------------------------

    def bodies(self) -> list[dict]:
        return [r["body"] for r in self.requests]

    @staticmethod
    def user_text(body: dict) -> str:
        """Every user message of a request, as text (image parts left out)."""
        out = []
        for m in body.get("messages", []):
            if m.get("role") != "user":
                continue
            c = m.get("content")
            out.append(c if isinstance(c, str) else "\n".join(p.get("text", "") for p in c if isinstance(p, dict)))
        return "\n".join(out)
