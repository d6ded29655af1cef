#!/usr/bin/env python3
"""Tests of `golem serve` (docs/serve.md) from a client in Python, the
standard library only:

    python3 tests/serve_test.py build/bin/golem

- the paper's Section 5.2 trace driven over the protocol gives the same
  events as `golem run --trace jsonl` (whose trace tests/test_paper_trace.cpp
  pins against the paper);
- a failed action is a disturbance (a locked door worked around), and a
  transient one is retried;
- bad messages get located errors and the server keeps serving;
- a stop message stops a program that never ends;
- on a Unix socket, a second client is told that the server is busy.
"""
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
sys.path.insert(0, os.path.join(ROOT, "examples", "06_python_client"))
import client as golem_client  # noqa: E402  (the example's client)

GOLEM = os.path.abspath(sys.argv[1])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED: " + what)


def paper_trace_is_the_cli_s():
    client = golem_client.GolemClient(GOLEM, cwd=ROOT)
    served = golem_client.run(client, "domains/blocks/blocks.pl", "tower : ?(goal)",
                              golem_client.exogenous_lines(os.path.join(ROOT, "domains/blocks/paper-5.2.exo")))
    check(client.close() == 0, "golem serve exits 0 when its input ends")
    ran = subprocess.run([GOLEM, "run", "domains/blocks/blocks.pl", "--exo", "domains/blocks/paper-5.2.exo",
                          "--trace", "jsonl"], cwd=ROOT, capture_output=True, text=True, check=True)
    expected = [json.loads(line) for line in ran.stdout.splitlines()]
    check([e for e in served if e["event"] != "start"] == [e for e in expected if e["event"] != "start"],
          "the paper trace over golem serve is golem run's")
    check(served[-1]["status"] == "completed", "the paper trace completes")


def failures_are_disturbances():
    client = golem_client.GolemClient(GOLEM, cwd=ROOT)
    attempts = {"go(o3)": 0}

    def answer(action):
        if action["action"] == "go(o4)" and action["n"] == 1:
            return {"type": "failed", "message": "the door is locked", "instead": "lock(hall, o4)"}
        if action["action"] == "go(o3)":
            attempts["go(o3)"] += 1
            if attempts["go(o3)"] == 1:
                return {"type": "failed", "message": "someone was in the way"}
        check(action["args"] == [action["action"][action["action"].index("(") + 1:-1]], "arguments are sent apart")
        return {"type": "done"}

    events = golem_client.run(client, "examples/05_robot_loop/office.pl", "deliver(o4)", [], answer)
    client.close()
    failed = [e for e in events if e["event"] == "action_failed"]
    plans = [e["plan"] for e in events if e["event"] == "recovery"]
    check([f["action"] for f in failed] == ["go(o4)", "go(o3)"], "both failures are reported as events")
    check(plans == [["go(o3)", "go(o4)"], ["go(o3)"]], "a way round the locked door, then a retry: %r" % plans)
    check(events[-1]["status"] == "completed", "the delivery completes")
    check(events[-1]["situation"] == ["lock(hall,o4)", "go(o3)", "go(o4)", "give_mail(o4)"],
          "the world's history: %r" % events[-1]["situation"])


def bad_messages_get_located_errors():
    client = golem_client.GolemClient(GOLEM, cwd=ROOT)
    client.send_line("not json")
    reply = client.receive()
    check(reply["type"] == "error" and reply["line"] == 1 and "not a JSON message" in reply["message"],
          "a line that is not JSON: %r" % reply)
    client.send({"type": "fly"})
    reply = client.receive()
    check(reply["type"] == "error" and reply["line"] == 2 and "unknown message type" in reply["message"],
          "an unknown type: %r" % reply)
    client.send({"type": "load", "domain": "no/such/domain.pl"})
    reply = client.receive()
    check(reply["type"] == "error" and reply["line"] == 3 and "no/such/domain.pl" in reply["message"],
          "a domain that is not there: %r" % reply)
    client.send({"type": "load", "domain": "examples/05_robot_loop/office.pl", "program": "fly(o4)"})
    reply = client.receive()
    check(reply["type"] == "error" and "fly" in reply["message"], "an unknown action: %r" % reply)
    client.send({"type": "done", "n": 1})
    reply = client.receive()
    check(reply["type"] == "error" and "no run" in reply["message"], "an answer before any run: %r" % reply)
    events = golem_client.run(client, "examples/05_robot_loop/office.pl", "deliver(o4)", [])
    check(events[-1]["status"] == "completed", "the server keeps serving after bad messages")
    client.close()


def stop_ends_a_program_that_never_ends():
    client = golem_client.GolemClient(GOLEM, cwd=ROOT)
    client.send({"type": "load", "domain": "domains/coffee_robot/coffee_robot.pl",
                 "program": "prioritized_interrupts([interrupt(true, wait)])", "options": {"mode": "brave"}})
    check(client.receive()["type"] == "loaded", "loaded")
    actions = 0
    while True:
        message = client.receive()
        if message.get("type") == "action":
            actions += 1
            if actions == 3:
                client.send({"type": "stop"})
            client.send({"type": "done", "n": message["n"]})
        elif message.get("type") == "finished":
            check(message["status"] == "stopped" and message["message"] == "stopped by the client",
                  "stopped by the client: %r" % message)
            break
    client.close()


def a_second_socket_client_is_told_the_server_is_busy():
    path = os.path.join(tempfile.mkdtemp(), "golem.sock")
    server = subprocess.Popen([GOLEM, "serve", "--socket", path], cwd=ROOT, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        for _ in range(500):
            if os.path.exists(path):
                break
            time.sleep(0.01)
        first = socket.socket(socket.AF_UNIX)
        first.connect(path)
        first_lines = first.makefile("r")
        check(json.loads(first_lines.readline())["type"] == "hello", "the first client is greeted")
        second = socket.socket(socket.AF_UNIX)
        second.connect(path)
        reply = json.loads(second.makefile("r").readline())
        check(reply["type"] == "error" and "one client at a time" in reply["message"], "busy: %r" % reply)
        second.close()
        first.sendall(b'{"type":"load","domain":"examples/05_robot_loop/office.pl"}\n')
        check(json.loads(first_lines.readline())["type"] == "loaded", "the first client is served on")
        while json.loads(first_lines.readline()).get("type") != "action":
            pass  # the run is in progress, waiting for the robot
        server.terminate()  # SIGTERM with a run in progress: the run stops, its trace finished; the server ends
        try:
            check(server.wait(timeout=60) == 130, "SIGTERM ends the server with status 130")
        except subprocess.TimeoutExpired:
            check(False, "SIGTERM ends the server")
            server.kill()  # so that reading the rest below ends
        rest = [json.loads(line) for line in first_lines]
        check(rest and rest[-1]["type"] == "finished" and rest[-1]["message"] == "interrupted by SIGTERM",
              "the run in progress ends with its trace: %r" % rest[-2:])
        first.close()
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()


paper_trace_is_the_cli_s()
failures_are_disturbances()
bad_messages_get_located_errors()
stop_ends_a_program_that_never_ends()
a_second_socket_client_is_told_the_server_is_busy()
print("%d failed" % len(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
