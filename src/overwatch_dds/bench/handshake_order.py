#!/usr/bin/env python3
"""Which enclave of a keystore starts the DDS-Security handshake with which (docs/security.md,
"Mixed vendors").

With PKI-DH both vendors derive a participant's GUID prefix from the SHA-256 of its
certificate's subject name (DDS-Security 9.3.1.2.5), and the participant with the lower GUID
starts the handshake. Fast DDS 2.9 starting it with Cyclone DDS fails, so a mixed pair works
only when the Cyclone side's enclave sorts first here. The order depends on the enclave names
alone (not on the keys), so it is the same for every keystore made by deploy/keystore.sh.

  src/overwatch_dds/bench/handshake_order.py KEYSTORE [--vendors r4=fastdds,r5=cyclonedds]

Prints the enclaves in handshake order; with --vendors (as launch_sim's; /world and
/map_server take the first robot's vendor, unnamed robots fastdds) also every pair of enclaves
on different vendors that must talk, and whether its handshake works. Needs openssl.
"""
import hashlib
import pathlib
import subprocess
import sys


def tlv(der, i):
    """(content start, content length) of the DER element at i."""
    length = der[i + 1]
    j = i + 2
    if length & 0x80:
        n = length & 0x7F
        length = int.from_bytes(der[j:j + n], "big")
        j += n
    return j, length


def subject_der(pem):
    der = subprocess.run(["openssl", "x509", "-in", str(pem), "-outform", "DER"],
                         capture_output=True, check=True).stdout
    cert, _ = tlv(der, 0)
    i, _ = tlv(der, cert)  # tbsCertificate: [0] version, serial, signature, issuer, validity, subject
    for _ in range(5):
        start, length = tlv(der, i)
        i = start + length
    start, length = tlv(der, i)
    return der[i:start + length]


# The DDS traffic between nodes of different robots or with the shared nodes (rt/clock from
# the world, sensors to the map server, messages between behaviors).
def must_talk(a, b):
    shared = {"/world", "/map_server"}
    if a in shared and b in shared:
        return False
    if a in shared or b in shared:
        other = b if a in shared else a
        return other.endswith("/bridge") or ("/world" in (a, b) and other.endswith("/behavior"))
    return a.endswith("/behavior") and b.endswith("/behavior")


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__.strip().splitlines()[-8], file=sys.stderr)
        return 2
    enclaves_dir = pathlib.Path(argv[0]) / "enclaves"
    certs = sorted(enclaves_dir.rglob("cert.pem"))
    if not certs:
        print(f"handshake_order: {enclaves_dir}: no enclaves", file=sys.stderr)
        return 2
    order = sorted(("/" + str(c.parent.relative_to(enclaves_dir)),
                    hashlib.sha256(subject_der(c)).hexdigest()) for c in certs)
    order.sort(key=lambda e: e[1])
    for name, digest in order:
        print(f"{digest[:12]}  {name}")
    if len(argv) >= 3 and argv[1] == "--vendors":
        pairs = dict(p.split("=") for p in argv[2].split(","))
        first = pairs[next(iter(pairs))]
        vendor = lambda e: first if e in ("/world", "/map_server") else pairs.get(e.split("/")[1], "fastdds")
        rank = {name: i for i, (name, _) in enumerate(order)}
        ok = True
        for a, _ in order:
            for b, _ in order:
                if rank[a] >= rank[b] or vendor(a) == vendor(b) or not must_talk(a, b):
                    continue
                works = vendor(a) == "cyclonedds"  # a starts the handshake
                ok = ok and works
                print(f"{a} ({vendor(a)}) starts with {b} ({vendor(b)}): "
                      f"{'works' if works else 'FAILS (Fast DDS starts)'}")
        print("mixed mission: " + ("every needed pair works" if ok else "a needed pair fails"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
