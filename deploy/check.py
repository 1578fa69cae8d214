#!/usr/bin/env python3
"""deploy/'s offline checks beyond kubernetes-validate (deploy/check.sh runs
them; see there).

  check.py manifests CERTS_DIR OUT_DIR
      cert-manager.yaml checked structurally against the fields of
      cert-manager's v1 Issuer and Certificate (kubernetes-validate has no
      schema for them); the names that must agree across files (Secrets and
      their keys, mount paths, the names in certificates and the names
      clients dial, Envoy's SDS files); the certificates make-certs.sh wrote
      in CERTS_DIR against cert-manager.yaml's; then NATS's configuration
      written to OUT_DIR with its certificate paths pointing at CERTS_DIR's
      (nats.conf for `nats-server -t`, nats-live.conf for a real start).
  check.py nats-client PORT CA_FILE PASSWORD HOST
      a running nats-server from nats-live.conf: TLS with the nats
      certificate under HOST, the name clayd dials (`manifests` prints
      it), and the user clayd logs in with
      PASSWORD; a wrong password and a plaintext client are refused.
"""

import json
import os
import re
import shutil
import socket
import ssl
import subprocess
import sys

import yaml

K8S = os.path.join(os.path.dirname(os.path.abspath(__file__)), "k8s")
README = os.path.join(os.path.dirname(K8S), "README.md")
problems = []


def need(ok, what):
    if not ok:
        problems.append(what)
    return ok


def load(name):
    with open(os.path.join(K8S, name)) as f:
        return [d for d in yaml.safe_load_all(f) if d is not None]


# --- cert-manager.io/v1, the fields of its CRDs that this file may use ----

CERT_SPEC = {
    "additionalOutputFormats", "commonName", "dnsNames", "duration", "emailAddresses",
    "encodeUsagesInRequest", "ipAddresses", "isCA", "issuerRef", "keystores", "literalSubject",
    "nameConstraints", "otherNames", "privateKey", "renewBefore", "renewBeforePercentage",
    "revisionHistoryLimit", "secretName", "secretTemplate", "signatureAlgorithm", "subject",
    "uris", "usages",
}
USAGES = {
    "signing", "digital signature", "content commitment", "key encipherment", "key agreement",
    "data encipherment", "cert sign", "crl sign", "encipher only", "decipher only", "any",
    "server auth", "client auth", "code signing", "email protection", "s/mime",
    "ipsec end system", "ipsec tunnel", "ipsec user", "timestamping", "ocsp signing",
    "microsoft sgc", "netscape sgc",
}
PRIVATE_KEY = {
    "algorithm": {"RSA", "ECDSA", "Ed25519"},
    "encoding": {"PKCS1", "PKCS8"},
    "rotationPolicy": {"Never", "Always"},
    "size": None,
}
SUBJECT = {
    "countries", "localities", "organizationalUnits", "organizations", "postalCodes",
    "provinces", "serialNumber", "streetAddresses",
}
ISSUER_SPEC = {"selfSigned", "ca", "acme", "vault", "venafi"}
CA_ISSUER = {"secretName", "crlDistributionPoints", "ocspServers", "issuingCertificateURLs"}
SELF_SIGNED = {"crlDistributionPoints"}
METADATA = {"name", "namespace", "labels", "annotations"}
GO_DURATION = re.compile(r"^(\d+(\.\d+)?(ns|us|µs|ms|s|m|h))+$")


def seconds(d):
    unit = {"ns": 1e-9, "us": 1e-6, "µs": 1e-6, "ms": 1e-3, "s": 1, "m": 60, "h": 3600}
    return sum(float(n) * unit[u] for n, _, u in re.findall(r"(\d+(\.\d+)?)(ns|us|µs|ms|s|m|h)", d))


def keys_within(where, obj, allowed):
    if need(isinstance(obj, dict), f"{where}: not a mapping"):
        for k in obj:
            need(k in allowed, f"{where}: unknown field `{k}`")


def string_list(where, v):
    need(isinstance(v, list) and all(isinstance(x, str) for x in v), f"{where}: not a list of strings")


def check_cert_manager(docs):
    issuers, certs = {}, {}
    for d in docs:
        kind, name = d.get("kind"), (d.get("metadata") or {}).get("name")
        where = f"cert-manager.yaml {kind}/{name}"
        keys_within(where, d, {"apiVersion", "kind", "metadata", "spec"})
        need(d.get("apiVersion") == "cert-manager.io/v1", f"{where}: apiVersion is not cert-manager.io/v1")
        keys_within(f"{where} metadata", d.get("metadata"), METADATA)
        need(isinstance(name, str) and re.fullmatch(r"[a-z0-9]([-a-z0-9.]*[a-z0-9])?", name or ""), f"{where}: bad name")
        spec = d.get("spec") or {}
        if kind == "Issuer":
            keys_within(f"{where} spec", spec, ISSUER_SPEC)
            need(len(spec) == 1, f"{where}: exactly one issuer type")
            if "ca" in spec:
                keys_within(f"{where} spec.ca", spec["ca"], CA_ISSUER)
                need(isinstance(spec["ca"].get("secretName"), str), f"{where}: spec.ca.secretName missing")
            if "selfSigned" in spec:
                keys_within(f"{where} spec.selfSigned", spec["selfSigned"] or {}, SELF_SIGNED)
            issuers[name] = spec
        elif kind == "Certificate":
            keys_within(f"{where} spec", spec, CERT_SPEC)
            need(isinstance(spec.get("secretName"), str), f"{where}: spec.secretName missing")
            ref = spec.get("issuerRef") or {}
            keys_within(f"{where} spec.issuerRef", ref, {"name", "kind", "group"})
            need(isinstance(ref.get("name"), str), f"{where}: spec.issuerRef.name missing")
            for f in ("dnsNames", "ipAddresses", "uris", "emailAddresses"):
                if f in spec:
                    string_list(f"{where} spec.{f}", spec[f])
            if "usages" in spec:
                string_list(f"{where} spec.usages", spec["usages"])
                for u in spec["usages"]:
                    need(u in USAGES, f"{where}: unknown usage `{u}`")
            pk = spec.get("privateKey") or {}
            keys_within(f"{where} spec.privateKey", pk, PRIVATE_KEY)
            for k, allowed in PRIVATE_KEY.items():
                if k in pk and allowed:
                    need(pk[k] in allowed, f"{where}: privateKey.{k} `{pk[k]}` not one of {sorted(allowed)}")
            if "size" in pk:
                need(isinstance(pk["size"], int), f"{where}: privateKey.size is not an integer")
            if "subject" in spec:
                keys_within(f"{where} spec.subject", spec["subject"], SUBJECT)
            for f in ("commonName", "secretName", "duration", "renewBefore"):
                if f in spec:
                    need(isinstance(spec[f], str), f"{where}: spec.{f} is not a string")
            for f in ("isCA", "encodeUsagesInRequest"):
                if f in spec:
                    need(isinstance(spec[f], bool), f"{where}: spec.{f} is not a boolean")
            for f in ("duration", "renewBefore"):
                if f in spec:
                    need(GO_DURATION.match(str(spec[f])), f"{where}: spec.{f} `{spec[f]}` is not a Go duration")
            if GO_DURATION.match(str(spec.get("duration", ""))):
                need(seconds(spec["duration"]) >= 3600, f"{where}: duration under the minimum of 1h")
                if GO_DURATION.match(str(spec.get("renewBefore", ""))):
                    need(300 <= seconds(spec["renewBefore"]) < seconds(spec["duration"]),
                         f"{where}: renewBefore must be at least 5m and less than the duration")
            certs[name] = spec
        else:
            need(False, f"{where}: kind is not Issuer or Certificate")
    for name, spec in certs.items():
        ref = spec.get("issuerRef") or {}
        need(ref.get("kind", "Issuer") == "Issuer" and ref.get("name") in issuers,
             f"Certificate/{name}: its issuer `{ref.get('name')}` is not an Issuer of this file")
    ca_secrets = {s["ca"]["secretName"] for s in issuers.values() if "ca" in s}
    for s in ca_secrets:
        need(any(c.get("secretName") == s and c.get("isCA") for c in certs.values()),
             f"the CA Issuer's Secret `{s}` is no CA Certificate's secretName")
    return {c["secretName"]: c for c in certs.values() if not c.get("isCA")}, ca_secrets


# --- names that must agree across the files -------------------------------

def pod_spec(docs, kind, name):
    for d in docs:
        if d.get("kind") == kind and d["metadata"]["name"] == name:
            return d["spec"]["template"]["spec"]
    raise SystemExit(f"check.py: no {kind}/{name}")


def secrets_used(spec, where, used, claims=()):
    """Secret name -> keys, from volumes and env; also mount path -> files."""
    files = {}
    volumes = {v["name"]: v for v in spec.get("volumes", [])}
    volumes.update({c: {} for c in claims})
    for c in spec["containers"]:
        for e in c.get("env", []):
            ref = (e.get("valueFrom") or {}).get("secretKeyRef")
            if ref:
                used.setdefault(ref["name"], set()).add(ref["key"])
        for m in c.get("volumeMounts", []):
            v = volumes.get(m["name"])
            need(v is not None, f"{where}: mount of unknown volume {m['name']}")
            if v is None:
                continue
            need("subPath" not in m, f"{where}: {m['mountPath']} is a subPath mount (the kubelet never updates those)")
            sources = [{"secret": {"name": v["secret"]["secretName"], "items": v["secret"].get("items")}}] \
                if "secret" in v else (v.get("projected") or {}).get("sources", [])
            for s in sources:
                sec = s.get("secret")
                if not sec:
                    continue
                need(sec.get("items"), f"{where}: Secret {sec['name']} mounted without `items` (the keys it needs)")
                for item in sec.get("items") or []:
                    used.setdefault(sec["name"], set()).add(item["key"])
                    files[os.path.join(m["mountPath"], item["path"])] = sec["name"]
    return files


def env_of(spec, container=None):
    c = spec["containers"][0] if container is None else next(x for x in spec["containers"] if x["name"] == container)
    return {e["name"]: e.get("value") for e in c.get("env", [])}


def dns_matches(pattern, host):
    """RFC 6125 as rustls/webpki and Go apply it: a wildcard is the whole
    leftmost label, with at least two labels after it."""
    if pattern.startswith("*."):
        rest = pattern[2:]
        return rest.count(".") >= 1 and host.endswith("." + rest) and "." not in host[: -len(rest) - 1]
    return pattern == host


def covered(host, cert, where):
    names = cert.get("dnsNames", []) + cert.get("ipAddresses", [])
    need(any(dns_matches(n, host) for n in names), f"{where}: `{host}` is not a name of Secret {cert['secretName']}")


def openssl_names(path):
    out = subprocess.run(["openssl", "x509", "-in", path, "-noout", "-ext", "subjectAltName,extendedKeyUsage"],
                         check=True, capture_output=True, text=True).stdout
    sans, ekus, section = set(), set(), None
    for line in out.splitlines():
        if "Subject Alternative Name" in line:
            section = "san"
        elif "Extended Key Usage" in line:
            section = "eku"
        elif line.startswith("    ") and section == "san":
            for part in line.split(","):
                kind, _, value = part.strip().partition(":")
                sans.add(value if kind == "DNS" else value.strip())
        elif line.startswith("    ") and section == "eku":
            ekus |= {p.strip() for p in line.split(",")}
    return sans, ekus


EKU_NAMES = {"TLS Web Server Authentication": "server auth", "TLS Web Client Authentication": "client auth"}
# make-certs.sh's file for each Certificate's Secret.
MADE_BY_SCRIPT = {
    "clayd-tls": "clayd", "nats-tls": "nats",
    "envoy-clayd-client": "envoy-client", "prometheus-clayd-client": "prometheus-client",
}
# Secrets made by hand (deploy/README.md says how), and their keys.
BY_HAND = {
    "clay-trust": {"ca.crt"}, "clayd-create-tokens": {"create-tokens"},
    "clayd-nats": {"password"}, "clayd-admin": {"token"},
}


def manifests(certs_dir, out_dir):
    by_cert, ca_secrets = check_cert_manager(load("cert-manager.yaml"))
    clayd_docs, nats_docs = load("clayd.yaml"), load("nats.yaml")
    clayd, nats = pod_spec(clayd_docs, "Deployment", "clayd"), pod_spec(nats_docs, "StatefulSet", "nats")
    used = {}
    clayd_files = secrets_used(clayd, "clayd.yaml", used)
    claims = [c["metadata"]["name"] for d in nats_docs if d.get("kind") == "StatefulSet"
              for c in d["spec"].get("volumeClaimTemplates", [])]
    nats_files = secrets_used(nats, "nats.yaml", used, claims)
    readme = open(README).read()
    for name, keys in used.items():
        if name in by_cert:
            need(keys <= {"tls.crt", "tls.key", "ca.crt"}, f"Secret {name}: keys {sorted(keys)} beyond a TLS Secret's")
        else:
            need(name in BY_HAND, f"Secret {name} is mounted but neither a Certificate's nor one made by hand")
            need(keys <= BY_HAND.get(name, set()), f"Secret {name}: keys {sorted(keys)}, expected {sorted(BY_HAND.get(name, []))}")
        need(name not in ca_secrets, f"Secret {name} holds the CA's private key and must not be mounted")
        need(f"`{name}`" in readme, f"deploy/README.md does not say how to make the Secret `{name}`")

    # clayd: every file its environment names is mounted.
    env = env_of(clayd)
    for var in ("CLAYD_TLS_CERT", "CLAYD_TLS_KEY", "CLAYD_TLS_CLIENT_CA", "CLAYD_CREATE_TOKENS",
                "CLAYD_STORE_CA", "CLAYD_STORE_PASSWORD_FILE"):
        need(env.get(var) in clayd_files, f"clayd.yaml: {var}={env.get(var)} is not a mounted file")
    need(clayd_files.get(env.get("CLAYD_TLS_CERT")) == "clayd-tls", "clayd.yaml: CLAYD_TLS_CERT is not clayd-tls's")
    health = int(env.get("CLAYD_HEALTH_ADDR", ":0").rsplit(":", 1)[1])
    c = clayd["containers"][0]
    for probe in ("readinessProbe", "livenessProbe"):
        need(c[probe].get("grpc", {}).get("port") == health, f"clayd.yaml: {probe} is not on CLAYD_HEALTH_ADDR's port")
    store = env.get("CLAYD_STORE", "")
    hosts = []
    for url in store.split(","):
        need(url.startswith("tls://"), f"clayd.yaml: CLAYD_STORE `{url}` is not tls://")
        hosts.append(url.split("://", 1)[-1].rsplit(":", 1)[0])
    for h in hosts:
        covered(h, by_cert["nats-tls"], "CLAYD_STORE")

    # NATS: the configuration's files are mounted; routes are covered.
    conf = next(d for d in nats_docs if d["kind"] == "ConfigMap")["data"]["nats.conf"]
    paths = set(re.findall(r"(?:cert_file|key_file|ca_file):\s*(\S+)", conf))
    for p in paths:
        need(nats_files.get(p) in ("nats-tls", "clay-trust"), f"nats.conf: {p} is not a mounted nats-tls or clay-trust file")
    for route in re.findall(r"nats://([^:\s]+):6222", conf):
        covered(route, by_cert["nats-tls"], "nats.conf routes")
        need(not any(dns_matches(n, route) for n in by_cert["clayd-tls"].get("dnsNames", [])),
             f"clayd's certificate names the route host {route}: it could open a route")
    need("$NATS_CLAYD_PASSWORD" in conf and "NATS_CLAYD_PASSWORD" in {e["name"] for e in nats["containers"][0]["env"]},
         "nats.conf's password variable is not in the NATS container's environment")
    need(env.get("CLAYD_STORE_USER") and re.search(r"user:\s*" + re.escape(env.get("CLAYD_STORE_USER") or "-"), conf),
         "clayd's CLAYD_STORE_USER is not a user of nats.conf")

    # Envoy: SDS files exist in the ConfigMap; names agree.
    envoy = load("envoy.yaml")[0]
    sds = next(d for d in load("envoy-sds.yaml") if d["kind"] == "ConfigMap")["data"]
    refs = []

    def walk(o):
        if isinstance(o, dict):
            if "sds_config" in o and "name" in o:
                refs.append((o["name"], o["sds_config"]["path_config_source"]["path"]))
            for v in o.values():
                walk(v)
        elif isinstance(o, list):
            for v in o:
                walk(v)
    walk(envoy)
    need(len(refs) == 3, f"envoy.yaml: expected 3 SDS secrets, found {refs}")
    for name, path in refs:
        key = path.removeprefix("/etc/envoy/sds/")
        need(key in sds, f"envoy.yaml: SDS file {path} is not in envoy-sds.yaml")
        if key in sds:
            names = [r["name"] for r in yaml.safe_load(sds[key])["resources"]]
            need(names == [name], f"envoy-sds.yaml {key}: resources {names}, envoy.yaml asks for {name}")
    listener = envoy["static_resources"]["listeners"][0]["filter_chains"][0]
    need("transport_socket" in listener, "envoy.yaml: the listener is not TLS")
    cluster = envoy["static_resources"]["clusters"][0]
    tls = cluster.get("transport_socket", {}).get("typed_config", {})
    need(tls, "envoy.yaml: the upstream to clayd is not TLS")
    if tls:
        covered(tls["sni"], by_cert["clayd-tls"], "envoy.yaml sni")
        for m in tls["common_tls_context"]["combined_validation_context"]["default_validation_context"]["match_typed_subject_alt_names"]:
            covered(m["matcher"]["exact"], by_cert["clayd-tls"], "envoy.yaml SAN match")

    # make-certs.sh and cert-manager.yaml make the same certificates.
    for secret, stem in MADE_BY_SCRIPT.items():
        spec = by_cert.get(secret)
        if not need(spec, f"cert-manager.yaml has no Certificate for {secret}"):
            continue
        sans, ekus = openssl_names(os.path.join(certs_dir, stem + ".crt"))
        want = set(spec.get("dnsNames", [])) | set(spec.get("ipAddresses", []))
        need(sans == want, f"{secret}: make-certs.sh names {sorted(sans)}, cert-manager.yaml {sorted(want)}")
        got = {EKU_NAMES.get(e, e) for e in ekus}
        want_eku = set(spec.get("usages", [])) - {"digital signature", "key encipherment"}
        need(got == want_eku, f"{secret}: make-certs.sh usages {sorted(got)}, cert-manager.yaml {sorted(want_eku)}")

    # NATS's configuration with its files in CERTS_DIR.
    tls_dir = os.path.join(out_dir, "nats-tls")
    os.makedirs(tls_dir, exist_ok=True)
    for name, src in (("tls.crt", "nats.crt"), ("tls.key", "nats.key"), ("ca.crt", "ca.crt")):
        shutil.copy(os.path.join(certs_dir, src), os.path.join(tls_dir, name))
    conf = conf.replace("/etc/nats-tls/", tls_dir + "/")
    with open(os.path.join(out_dir, "nats.conf"), "w") as f:
        f.write(conf)
    live = conf.replace("/data/jetstream", os.path.join(out_dir, "jetstream"))
    live = live.replace("/var/run/nats/nats.pid", os.path.join(out_dir, "nats.pid"))
    with open(os.path.join(out_dir, "nats-live.conf"), "w") as f:
        f.write(live)
    return hosts[0]


def nats_client(port, ca, password, host):
    def connect(user, pw, tls):
        s = socket.create_connection(("127.0.0.1", port), timeout=5)
        f = s.makefile("rb")
        info = json.loads(f.readline().split(b" ", 1)[1])
        if tls:
            s = ssl.create_default_context(cafile=ca).wrap_socket(s, server_hostname=host)
            f = s.makefile("rb")
        s.sendall(b"CONNECT " + json.dumps({"user": user, "pass": pw, "verbose": False, "pedantic": False,
                                            "tls_required": tls}).encode() + b"\r\nPING\r\n")
        try:
            return info, f.readline().decode().strip()
        except (OSError, ssl.SSLError) as e:
            return info, f"closed: {e}"
        finally:
            s.close()

    info, line = connect("clayd", password, True)
    need(info.get("tls_required") and info.get("auth_required"), f"NATS INFO does not require TLS and auth: {info}")
    need(line == "PONG", f"clayd over TLS (as {host}) was not let in: {line!r}")
    _, line = connect("clayd", password + "-wrong", True)
    need("Authorization Violation" in line, f"a wrong password was not refused: {line!r}")
    _, line = connect("clayd", password, False)
    need(line != "PONG", "a plaintext client was let in")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "manifests":
        print(manifests(sys.argv[2], sys.argv[3]))
    elif len(sys.argv) == 6 and sys.argv[1] == "nats-client":
        nats_client(int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5])
    else:
        raise SystemExit(__doc__)
    for p in problems:
        print("deploy/check.py:", p, file=sys.stderr)
    sys.exit(1 if problems else 0)
