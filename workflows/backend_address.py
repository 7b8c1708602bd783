"""``--backend`` of ``study run``: ``loky`` (local worker processes) or ``dask://HOST:PORT``.

Checked as text before anything else runs, so a bad address is one line even when the campaign has
nothing left to evaluate and no connection is ever made (docs/reliability.md, "Bad input"): the scheme
is ``dask``, the host a DNS name (RFC 1123 labels of letters, digits and ``-``), an IPv4 address or an
IPv6 address in brackets, and the port an integer in 1 .. 65535. Whether a scheduler answers there is
known only when something must be evaluated (``workflows.evaluator``: one line as well)."""

from __future__ import annotations

import ipaddress
import re

from simulators.errors import InputError

EXPECTED = "loky or dask://HOST:PORT (HOST a host name or IP address, PORT in 1..65535)"
_LABEL = re.compile(r"(?!-)[A-Za-z0-9-]{1,63}(?<!-)\Z")


def parse_backend(text: str | None) -> str | None:
    """``None``/``loky`` -> ``None`` (local processes); ``dask://HOST:PORT`` -> ``tcp://HOST:PORT``.
    Anything else is an :class:`InputError` naming ``--backend`` and the part that is wrong."""
    if text is None or text in ("", "loky"):
        return None
    scheme, sep, address = text.partition("://")
    if not sep or scheme != "dask":
        raise InputError(None, "--backend", EXPECTED, got=text)
    host, colon, port = address.rpartition(":")
    if not colon or not host:
        raise InputError(None, "--backend", f"{EXPECTED}: no HOST:PORT after dask://", got=text)
    if not (port.isascii() and port.isdigit()) or not 1 <= int(port) <= 65535:
        raise InputError(None, "--backend", f"{EXPECTED}: the port is not in 1..65535", got=text)
    if not _valid_host(host):
        raise InputError(None, "--backend", f"{EXPECTED}: the host is not a host name or IP address",
                         got=text)
    return f"tcp://{host}:{int(port)}"


def _valid_host(host: str) -> bool:
    """A bracketed IPv6 address, an IPv4 address, or a DNS name of at most 253 characters."""
    if host.startswith("[") and host.endswith("]"):
        try:
            return ipaddress.ip_address(host[1:-1]).version == 6
        except ValueError:
            return False
    if re.fullmatch(r"[0-9.]+", host):  # all digits and dots: must be a dotted IPv4 address
        try:
            ipaddress.IPv4Address(host)
            return True
        except ValueError:
            return False
    name = host[:-1] if host.endswith(".") else host
    return 0 < len(name) <= 253 and all(_LABEL.match(label) for label in name.split("."))
