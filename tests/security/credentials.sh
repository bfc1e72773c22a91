# deploy/security/make_credentials.sh: every certificate verifies against the
# identity CA, every governance and permissions document against the
# permissions CA (S/MIME), and each role is granted exactly its topics.
source "$(dirname "$0")/common.sh"
cred="$scratch/cred"
credentials "$cred"
roles="rig observer controller supervisor recorder operator monitor launch node"
for role in $roles; do
  openssl verify -CAfile "$cred/identity_ca.pem" "$cred/$role/cert.pem" > /dev/null ||
    fail "$role: certificate does not verify"
  openssl verify -CAfile "$cred/permissions_ca.pem" "$cred/$role/cert.pem" > /dev/null 2>&1 &&
    fail "$role: certificate verifies against the permissions CA (the CAs must differ)"
  openssl smime -verify -text -in "$cred/$role/permissions.p7s" -CAfile "$cred/permissions_ca.pem" \
    -out "$scratch/$role.xml" 2> /dev/null || fail "$role: permissions signature"
  [ "$(stat -c %a "$cred/$role/key.pem")" = 600 ] || fail "$role: key.pem is not 0600"
done
for g in sign encrypt; do
  openssl smime -verify -text -in "$cred/governance_$g.p7s" -CAfile "$cred/permissions_ca.pem" \
    -out "$scratch/governance_$g.xml" 2> /dev/null || fail "governance_$g signature"
done
python3 - "$scratch" <<'PY'
import sys, xml.etree.ElementTree as ET
root = sys.argv[1]
state, command, estimate, reference = "servo/rig/state", "servo/rig/command", "servo/observer/estimate", "servo/reference"
status, operator, heartbeat, outputs = "servo/supervisor/status", "servo/operator/command", "servo/service/status", "servo/controller/*/output"
everything = {state, command, estimate, reference, status, operator, heartbeat, outputs}
expected = {
    "rig": ({state, heartbeat}, {command, heartbeat}),
    "observer": ({estimate, heartbeat}, {state}),
    "controller": ({outputs, heartbeat}, {state, reference, estimate, status}),
    "supervisor": ({reference, command, status, heartbeat}, {state, operator, outputs, estimate}),
    "recorder": ({heartbeat}, everything),
    "operator": ({operator}, everything),
    "monitor": (set(), everything),
    "launch": ({heartbeat}, everything),
}
expected["node"] = tuple(set().union(*(expected[r][i] for r in ("rig", "observer", "controller", "supervisor"))) for i in (0, 1))
for role, (pub, sub) in expected.items():
    doc = ET.parse(f"{root}/{role}.xml").getroot()
    grants = doc.findall("./permissions/grant")
    assert len(grants) == 1, (role, len(grants))
    g = grants[0]
    assert g.findtext("subject_name") == f"O=Servo,CN={role}", (role, g.findtext("subject_name"))
    assert g.findtext("default") == "DENY", role
    rules = g.findall("allow_rule")
    assert len(rules) == 1 and not g.findall("deny_rule"), role
    got_pub = {t.text for t in rules[0].findall("./publish/topics/topic")}
    got_sub = {t.text for t in rules[0].findall("./subscribe/topics/topic")}
    assert got_pub == pub, (role, "publishes", sorted(got_pub ^ pub))
    assert got_sub == sub, (role, "subscribes", sorted(got_sub ^ sub))
    print(f"{role}: publishes {len(pub)}, subscribes {len(sub)} topics, as expected")
for kind in ("sign", "encrypt"):
    rule = ET.parse(f"{root}/governance_{kind}.xml").getroot().find("./domain_access_rules/domain_rule")
    assert rule.findtext("allow_unauthenticated_participants") == "false"
    assert rule.findtext("enable_join_access_control") == "true"
    for k in ("discovery_protection_kind", "liveliness_protection_kind"):
        assert rule.findtext(k) == kind.upper(), (kind, k)
    for t in rule.findall("./topic_access_rules/topic_rule"):
        assert t.findtext("metadata_protection_kind") == kind.upper(), (kind, t.findtext("topic_expression"))
        # SIGN: the submessage's GMAC covers the payload (see make_credentials.sh).
        assert t.findtext("data_protection_kind") == ("NONE" if kind == "sign" else "ENCRYPT"), kind
        for k in ("enable_read_access_control", "enable_write_access_control", "enable_discovery_protection"):
            assert t.findtext(k) == "true", (kind, k)
    print(f"governance_{kind}: authenticated only, {kind.upper()} everywhere")
PY
echo "PASS"
