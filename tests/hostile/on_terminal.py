"""Runs a command whose stdout, and controlling terminal, is a pseudo-terminal: as a user at a
terminal runs it. What reached the terminal goes to our stdout, the command's stderr to our
stderr; our status is the command's.
Usage: on_terminal.py COMMAND [ARGS...]"""
import os
import pty
import subprocess
import sys

master, slave = pty.openpty()
name = os.ttyname(slave)


def take_terminal():
    # A session of its own whose controlling terminal is the pty: /dev/tty names it.
    os.setsid()
    os.close(os.open(name, os.O_RDWR))


child = subprocess.Popen(sys.argv[1:], stdin=subprocess.DEVNULL, stdout=slave, stderr=None,
                         preexec_fn=take_terminal)
os.close(slave)
seen = b""
while True:
    try:
        chunk = os.read(master, 65536)
    except OSError:  # EIO: every holder of the slave has closed it
        break
    if not chunk:
        break
    seen += chunk
sys.stdout.buffer.write(seen)
sys.exit(child.wait())
