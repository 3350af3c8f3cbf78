"""Drives the system's headless Chromium over the DevTools protocol, with a
minimal WebSocket client (RFC 6455, client side: masked frames out, whole
messages in) so that the test needs nothing beyond Python and Debian's
chromium. Used by test_console_mission.py."""
import base64
import json
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import tempfile
import time
import urllib.parse
import urllib.request

# What the page shows, read from its DOM: the elements an operator sees.
PROBE = """(() => {
  const rows = [...document.querySelectorAll("#uavs tr.uav-row")].map((tr) => ({
    id: Number(tr.dataset.uav), state: tr.dataset.state, cls: tr.className,
    cells: [...tr.children].map((td) => td.textContent) }));
  return JSON.stringify({
    connection: document.getElementById("connection").dataset.state,
    summary: document.getElementById("summary").textContent,
    clock: document.getElementById("mission-clock").textContent,
    rows, events: document.querySelectorAll("#events li").length,
    pois: document.querySelectorAll("#pois tr.poi-row").length,
    plan: { version: Number(document.getElementById("plan-summary").dataset.version),
            summary: document.getElementById("plan-summary").textContent,
            result: document.getElementById("plan-result").textContent,
            edit_rows: document.querySelectorAll("#edit-pois tr.edit-poi").length },
    deviation_series: Object.values(deviations).filter((s) => s.length > 1).length,
    prize: document.getElementById("prize").dataset.prize,
    explored: explored && { columns: exploredCells.size, drawn: exploredDrawn, count: explored.count,
                            label: explored.label, updates_fused: explored.updates_fused,
                            shown: document.getElementById("show-explored").checked },
    world: world && { label: world.label, shown: document.getElementById("show-world").checked } });
})()"""


class WebSocket:
    def __init__(self, url, timeout_s):
        u = urllib.parse.urlparse(url)
        self.sock = socket.create_connection((u.hostname, u.port), timeout=timeout_s)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {u.path} HTTP/1.1\r\nHost: {u.hostname}:{u.port}\r\n"
                           "Upgrade: websocket\r\nConnection: Upgrade\r\n"
                           f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                raise ConnectionError("DevTools closed the handshake")
            head += chunk
        if b" 101 " not in head.split(b"\r\n")[0]:
            raise ConnectionError(head.decode(errors="replace"))

    def _read(self, n):
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                raise ConnectionError("DevTools closed the connection")
            data += chunk
        return data

    def send(self, text):
        payload = text.encode()
        mask = os.urandom(4)
        n = len(payload)
        header = bytes([0x81])  # FIN, text
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def recv(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise ConnectionError("DevTools closed the connection")
            if opcode in (0x9, 0xA):  # ping / pong: not used by DevTools
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()


class Page:
    """One headless Chromium with one page; close() ends the browser."""

    def __init__(self, timeout_s=60):
        exe = shutil.which("chromium")
        assert exe, "chromium is not installed (deploy/install-deps.sh installs it)"
        self.profile = tempfile.mkdtemp(prefix="console-chromium-")
        # --no-sandbox: tests may run as root, where Chromium's sandbox refuses to start.
        self.proc = subprocess.Popen(
            [exe, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--window-size=1500,1100", "--remote-debugging-port=0",
             f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            self._connect(timeout_s)
        except BaseException:
            self.close()
            raise

    def _connect(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        browser_ws = None
        while time.monotonic() < deadline and browser_ws is None:
            line = self.proc.stderr.readline()
            if not line and self.proc.poll() is not None:
                break
            m = re.search(r"DevTools listening on (ws://\S+)", line)
            if m:
                browser_ws = m.group(1)
        assert browser_ws, "chromium printed no DevTools address"
        port = urllib.parse.urlparse(browser_ws).port
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
            target = next(t for t in json.loads(r.read()) if t["type"] == "page")
        self.ws = WebSocket(target["webSocketDebuggerUrl"], timeout_s)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self.next_id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg["result"]

    def open(self, url):
        self.call("Page.enable")
        self.call("Page.navigate", url=url)

    def shown(self):
        r = self.call("Runtime.evaluate", expression=PROBE, returnByValue=True)
        value = r.get("result", {}).get("value")
        return json.loads(value) if isinstance(value, str) else None

    def explored_cells(self):
        """(leaf edge m, [[ix, iy, kz_lo, kz_hi], ...]) of the explored layer the page holds."""
        v = json.loads(self.evaluate(
            "JSON.stringify({leaf_m: explored.leaf_m, cells: [...exploredCells.values()]})"))
        return v["leaf_m"], v["cells"]

    def evaluate(self, expression):
        """The value of a JavaScript expression in the page (JSON-serializable)."""
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails']}")
        return r.get("result", {}).get("value")

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        # The whole group: the browser's zygote, renderer and crash handler too.
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)
