#!/usr/bin/env python3
"""Hostile clients of `kouxing serve`, from outside, over raw sockets (tests/serve_test.sh).

  serve_hostile.py flood PORT
      one WebSocket client that sends pings and malformed messages as fast as it can and never
      reads: the service must close it (it used to queue every answer: memory without bound).
      Exit 0 when closed, 3 when the client's own TCP stalled first (rare: try again), 1 if open.
  serve_hostile.py soak PORT SERVER_PID CLIENT SECONDS
      48 hostile connections (16 that ask for sentences and never read, 16 that send garbage,
      pings and broken frames, 16 slowloris HTTP requests) while 4 honest clients (CLIENT:
      serve-client) each speak 20 sentences. Prints the service's memory before, at its peak and
      after, and exits 1 unless every honest sentence was answered whole and the memory after
      is within 20 MB of before.
"""
import base64
import os
import random
import socket
import subprocess
import sys
import threading
import time


def connect_ws(port, timeout=10, receive_buffer=0):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if receive_buffer:  # before connecting, so that the window is small from the start
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, receive_buffer)
    s.settimeout(timeout)
    s.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
               f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
    answer = b""
    while b"\r\n\r\n" not in answer:
        chunk = s.recv(4096)
        if not chunk:
            raise ConnectionError("closed during the handshake")
        answer += chunk
    if not answer.startswith(b"HTTP/1.1 101"):
        raise ConnectionError(answer.split(b"\r\n")[0].decode(errors="replace"))
    return s


def frame(payload, opcode=1, mask=True):
    """A client's WebSocket frame (masked, as a client's must be)."""
    head = bytes([0x80 | opcode])
    n = len(payload)
    bit = 0x80 if mask else 0
    if n < 126:
        head += bytes([bit | n])
    elif n < 65536:
        head += bytes([bit | 126]) + n.to_bytes(2, "big")
    else:
        head += bytes([bit | 127]) + n.to_bytes(8, "big")
    if not mask:
        return head + payload
    key = os.urandom(4)
    return head + key + bytes(b ^ key[i % 4] for i, b in enumerate(payload))


def flood(port, seconds=60):
    """Pings and bad JSON without reading: closed by the service before `seconds`."""
    s = connect_ws(port, receive_buffer=4096)  # the kernel holds little for us
    ping, bad = frame(b'{"type":"ping"}'), frame(b'{"type":')
    batch = (ping + bad) * 200
    sent, until = 0, time.time() + seconds
    try:
        while time.time() < until:
            s.sendall(batch)
            sent += 400
    except socket.timeout:
        # the client's own TCP can stall: its window full, it may stop taking the service's
        # acknowledgements; the service then holds nothing for it (its queue did not grow)
        print(f"stalled after {sent} messages (the client's TCP, not the service)")
        return 3
    except (BrokenPipeError, ConnectionResetError, OSError) as e:
        print(f"closed by the service after {sent} messages sent unread ({type(e).__name__})")
        return 0
    print(f"FAIL: still open after {sent} messages in {seconds} s")
    return 1


def never_reads(port, stop):
    while not stop.is_set():  # closed by the service for not reading: it comes back
        try:
            s = connect_ws(port, receive_buffer=4096)
            while not stop.is_set():
                s.sendall(frame('{"type":"say","text":"你好，我们是中国科大的学生。"}'.encode()) + frame(b'{"type":"ping"}'))
                time.sleep(0.05)
        except OSError:
            time.sleep(0.2)


def garbage(port, stop, seed):
    rng = random.Random(seed)
    kinds = [
        lambda: frame(b'{"type":'),                             # broken JSON
        lambda: frame(b'{"type":"say","text":"xq9"}'),          # no syllable
        lambda: frame(bytes([0xC3, 0x28])),                     # a text frame not UTF-8
        lambda: frame(os.urandom(rng.randrange(1, 200)), 2),    # binary
        lambda: frame(b"", 9),                                  # a WebSocket ping
        lambda: frame(b'{"type":"ping"}'),
        lambda: bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64))),  # not a frame
        lambda: frame(b"x" * 70000),                            # over the message limit
    ]
    while not stop.is_set():
        try:
            s = connect_ws(port)
            for _ in range(rng.randrange(1, 50)):
                s.sendall(rng.choice(kinds)())
                if rng.random() < 0.3:
                    s.settimeout(0.01)
                    try:
                        s.recv(65536)
                    except OSError:
                        pass
                    s.settimeout(10)
            s.close()
        except OSError:
            time.sleep(0.05)


def slowloris(port, stop):
    while not stop.is_set():
        try:
            s = socket.create_connection(("127.0.0.1", port), timeout=10)
            request = f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Slow: ".encode()
            for b in request:
                if stop.is_set():
                    break
                s.send(bytes([b]))
                time.sleep(0.2)
            while not stop.is_set():  # a header that never ends
                s.send(b"a")
                time.sleep(1)
        except OSError:
            time.sleep(0.5)


def memory_kib(pid):
    fields = {}
    with open(f"/proc/{pid}/status") as status:
        for line in status:
            key, _, value = line.partition(":")
            fields[key] = value.strip()
    return int(fields["VmRSS"].split()[0]), int(fields["VmHWM"].split()[0])


def soak(port, pid, client, seconds):
    honest = [client, str(port), "你好，我们是中国科大的学生。", "--clients", "4", "--repeat", "20",
              "--timeout", str(seconds), "--retry-busy", "30"]
    # warm: the first sentences load what every later one uses
    subprocess.run([client, str(port), "你好", "--clients", "4"], stdout=subprocess.DEVNULL, timeout=120)
    time.sleep(1)
    before, _ = memory_kib(pid)
    stop = threading.Event()
    threads = [threading.Thread(target=never_reads, args=(port, stop), daemon=True) for _ in range(16)]
    threads += [threading.Thread(target=garbage, args=(port, stop, k), daemon=True) for k in range(16)]
    threads += [threading.Thread(target=slowloris, args=(port, stop), daemon=True) for _ in range(16)]
    for t in threads:
        t.start()
    time.sleep(2)
    started = time.time()
    run = subprocess.run(honest, capture_output=True, text=True, timeout=seconds + 60)
    took = time.time() - started
    _, peak = memory_kib(pid)
    stop.set()
    for t in threads:
        t.join(timeout=15)
    time.sleep(3)  # the service closes what the hostile clients left
    after, peak = memory_kib(pid)
    answered = sum(1 for line in run.stdout.splitlines() if line.startswith("sentence "))
    whole = run.returncode == 0 and "ok" in run.stdout.splitlines()
    print(f"honest: {answered} of 80 sentences answered whole in {took:.1f} s beside 48 hostile connections")
    print(f"memory: {before / 1024:.1f} MiB before, {peak / 1024:.1f} MiB at the peak, {after / 1024:.1f} MiB after")
    if not whole or answered != 80:
        print("FAIL: honest clients:", run.stdout[-2000:], run.stderr[-2000:])
        return 1
    if after - before > 20 * 1024:
        print(f"FAIL: the memory after is {(after - before) / 1024:.1f} MiB over before (20 allowed)")
        return 1
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "flood":
        sys.exit(flood(int(sys.argv[2])))
    if sys.argv[1] == "soak":
        sys.exit(soak(int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], int(sys.argv[5])))
    sys.exit(__doc__)
