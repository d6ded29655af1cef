#!/usr/bin/env python3
"""Example 6: the paper's Section 5.2 trace, driven over `golem serve`.

A robot that is not written in C++ talks to the monitor in JSON lines
(docs/serve.md): it loads a domain and a program, performs each action it
is sent and answers "done", and, asked what happened during each step
(the handshake), reports the world's exogenous programs.  Here the world
is the paper's: the disturbances of domains/blocks/paper-5.2.exo.

    python3 examples/06_python_client/client.py build/bin/golem

Only the standard library.  GolemClient is reused by tests/serve_test.py.
"""
import json
import os
import subprocess
import sys


class GolemClient:
    """One `golem serve` process on pipes, one JSON message per line."""

    def __init__(self, golem, cwd=None):
        self.process = subprocess.Popen([golem, "serve"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        cwd=cwd, text=True, bufsize=1)
        hello = self.receive()
        assert hello["type"] == "hello" and hello["protocol"] == 1, hello

    def send(self, message):
        self.process.stdin.write(json.dumps(message) + "\n")
        self.process.stdin.flush()

    def send_line(self, line):
        self.process.stdin.write(line + "\n")
        self.process.stdin.flush()

    def receive(self):
        line = self.process.stdout.readline()
        if not line:
            raise EOFError("golem serve closed its output")
        return json.loads(line)

    def close(self):
        self.process.stdin.close()
        self.process.wait(timeout=30)
        return self.process.returncode


def run(client, domain, program, exogenous, answer=lambda action: {"type": "done"}):
    """Loads `domain` and `program` with the handshake, answers each action
    with answer(action), reports exogenous[n - 1] (if any) during step n,
    and returns the trace's events (the lines with an "event" key)."""
    client.send({"type": "load", "domain": domain, "program": program, "handshake": True})
    loaded = client.receive()
    assert loaded["type"] == "loaded", loaded
    events = []
    while True:
        message = client.receive()
        if "event" in message:
            events.append(message)
        elif message["type"] == "action":
            reply = dict(answer(message))
            reply["n"] = message["n"]
            client.send(reply)
        elif message["type"] == "report":
            n = message["n"]
            if n <= len(exogenous) and exogenous[n - 1] != "noOp":
                client.send({"type": "exogenous", "program": exogenous[n - 1]})
            client.send({"type": "reported", "n": n})
        elif message["type"] == "finished":
            return events
        else:
            raise RuntimeError("unexpected message: %r" % message)


def exogenous_lines(path):
    """The exogenous programs of an exogenous file, one per step."""
    with open(path) as f:
        lines = [line.strip() for line in f]
    return [line.rstrip(".") for line in lines if line and not line.startswith(("%", "#"))]


def main():
    golem = sys.argv[1] if len(sys.argv) > 1 else "build/bin/golem"
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    client = GolemClient(golem, cwd=root)
    events = run(client, "domains/blocks/blocks.pl", "tower : ?(goal)",
                 exogenous_lines(os.path.join(root, "domains/blocks/paper-5.2.exo")))
    for event in events:
        if event["event"] == "step" and event["action"]:
            print("step %d: %s" % (event["n"], event["action"]))
        elif event["event"] == "recovery":
            print("  recovery: %s" % " : ".join(event["plan"]))
    end = events[-1]
    print("ended: %s after %d steps" % (end["status"], end["steps"]))
    print("final situation: %s" % ", ".join(end["situation"]))
    client.close()
    return 0 if end["status"] == "completed" else 1


if __name__ == "__main__":
    sys.exit(main())
