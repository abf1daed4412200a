"""Pinocchio's reduced model of the Panda with both finger joints locked, for
tests/locked_joints.rs.

usage: locked_reference.py URDF OPENING

The <mimic> of panda_finger_joint2 is removed so Pinocchio keeps both finger
joints; pin.buildReducedModel then locks them at OPENING (m), merging each
finger into the hand. Five random (q, v) of numpy's default_rng(7) inside the
limits: M(q), C(q, v) v + g(q) and the placement of panda_hand_tcp, as JSON
on stdout (floats round-trip).
"""

import json
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

urdf, opening = sys.argv[1], float(sys.argv[2])
root = ET.parse(urdf).getroot()
for j in root.findall("joint"):
    for m in j.findall("mimic"):
        j.remove(m)
for l in root.findall("link"):
    for tag in ("visual", "collision"):
        for e in l.findall(tag):
            l.remove(e)
model = pin.buildModelFromXML(ET.tostring(root, encoding="unicode"))
q_ref = pin.neutral(model)
ids = [model.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
for i in ids:
    q_ref[model.joints[i].idx_q] = opening
red = pin.buildReducedModel(model, ids, q_ref)
data = red.createData()
rng = np.random.default_rng(7)
out = []
for _ in range(5):
    q = rng.uniform(red.lowerPositionLimit, red.upperPositionLimit)
    v = rng.uniform(-1, 1, red.nv)
    M = pin.crba(red, data, q); M = np.triu(M) + np.triu(M, 1).T
    h = pin.nonLinearEffects(red, data, q, v)
    pin.framesForwardKinematics(red, data, q)
    tcp = data.oMf[red.getFrameId("panda_hand_tcp")]
    out.append({"q": q.tolist(), "v": v.tolist(), "M": M.tolist(), "h": h.tolist(), "tcp": tcp.homogeneous.tolist()})
print(json.dumps({"nv": red.nv, "samples": out}))
