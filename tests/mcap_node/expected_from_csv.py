"""A run's CSV (servo-experiment or servo-launch) as check_trace.mjs expectations.

  python3 expected_from_csv.py RUN.csv EXPECTED.csv COUNTS.json ACTIVE [--reference-ahead]

Writes topic,sequence,field,value rows (values copied verbatim: shortest round-trip text, exact doubles)
for every cycle, and the message count of every topic. The driving controller's output is what
the CSV's controller columns hold. --reference-ahead: Reference(k + 1) goes out with the decision
of cycle k (the per-process supervisor), so the last cycle's is one more.
"""
import csv
import json
import sys
from decimal import Decimal

run_csv, expected_csv, counts_json, active = sys.argv[1:5]
ahead = "--reference-ahead" in sys.argv[5:]
rows = list(csv.DictReader(open(run_csv)))
cycles = len(rows)
controllers = ["dsftsc_feso", "dsftsc", "dsc", "pid"]
outputs = {c: f"servo/controller/{c}/output" for c in controllers}
fields = {
    "servo/rig/state": [("load_position", "load_position"), ("motor_position", "motor_position"),
                        ("load_speed", "load_speed"), ("motor_speed", "motor_speed"),
                        ("true_lumped_disturbance", "lumped_disturbance"),
                        ("true_disturbance_torque", "disturbance_torque")],
    "servo/reference": [("position", "reference")],
    "servo/observer/estimate": [("z5", "disturbance_estimate")],
    "servo/rig/command": [("current_command", "current_command")],
    "servo/supervisor/status": [],
}
for c, topic in outputs.items():
    fields[topic] = [("speed_command", "speed_command"), ("current_command", "controller_current"),
                     ("position_error", "error"), ("compensation_current", "compensation_current"),
                     ("rho1", "rho1"), ("rho2", "rho2"), ("sigma0", "sigma0"),
                     ("epsilon", "epsilon"), ("varsigma", "varsigma")] if c == active else []
with open(expected_csv, "w") as f:
    f.write("topic,sequence,field,value\n")
    for k, row in enumerate(rows):
        log_time = int(Decimal(row["t"]) * 1000000000)  # t is %.6f: exact in ns
        for topic, pairs in fields.items():
            f.write(f"{topic},{k},cycle,{k}\n")
            f.write(f"{topic},{k},@log_time,{log_time}\n")
            f.write(f"{topic},{k},@publish_time,{log_time}\n")
            for field, column in pairs:
                f.write(f"{topic},{k},{field},{row[column]}\n")
        f.write(f"servo/supervisor/status,{k},active_controller,{active}\n")
    if ahead:
        f.write(f"servo/reference,{cycles},cycle,{cycles}\n")
        f.write(f"servo/reference,{cycles},@log_time,{cycles * 1000000}\n")
counts = {topic: cycles for topic in fields}
if ahead:
    counts["servo/reference"] = cycles + 1
json.dump(counts, open(counts_json, "w"))
print(cycles)
