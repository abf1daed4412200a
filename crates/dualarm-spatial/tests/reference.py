"""Pinocchio's and MuJoCo's values on a URDF sub-chain, for tests/peers.rs.

usage: reference.py URDF BASE TIP SEED COUNT OUT.json [MUJOCO_COUNT]

The sub-chain base -> tip is cut from the URDF text here, independently of
the Rust loader, by the rule of docs/spatial.md: the moving joints on the
path base -> tip, every link attached to the base or to a moving body of the
path through fixed joints only, nothing else. Pinocchio builds its model from
that pruned URDF (it merges fixed links itself); MuJoCo loads the same text
less the inertials of the links fixed to the base (see prune).
Random (q, v, a, tau) from numpy's default_rng(SEED); q inside the joint
limits (a continuous joint: an angle in [-pi, pi], given to Pinocchio as
(cos, sin)). Every float is written with repr (round-trip).
"""

import json
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin


def prune(text, base, tip):
    root = ET.fromstring(text)
    joints = [j for j in root.findall("joint")]
    parent_of = {j.find("child").get("link"): j for j in joints}
    children = {}
    for j in joints:
        children.setdefault(j.find("parent").get("link"), []).append(j)
    path = []
    link = tip
    while link != base:
        j = parent_of[link]
        path.append(j)
        link = j.find("parent").get("link")
    path.reverse()
    anchors = [base] + [j.find("child").get("link") for j in path if j.get("type") != "fixed"]
    keep_links, keep_joints, on_base = set(), set(j.get("name") for j in path), set()
    for a in anchors:
        stack = [a]
        while stack:
            l = stack.pop()
            keep_links.add(l)
            if a == base:
                on_base.add(l)
            for j in children.get(l, []):
                if j.get("type") == "fixed":
                    keep_joints.add(j.get("name"))
                    stack.append(j.find("child").get("link"))
    for l in list(root.findall("link")):
        if l.get("name") not in keep_links:
            root.remove(l)
        else:
            for tag in ("visual", "collision"):
                for e in l.findall(tag):
                    l.remove(e)
    for e in list(root):
        if e.tag == "joint" and e.get("name") not in keep_joints:
            root.remove(e)
        elif e.tag not in ("link", "joint"):
            root.remove(e)
    chain = [j.get("name") for j in path if j.get("type") != "fixed"]
    pruned = ET.tostring(root, encoding="unicode")
    # For MuJoCo, the links fixed to the base lose their <inertial>: they do not
    # move, so they take no part in the dynamics, and MuJoCo refuses some of
    # theirs (TIAGo's antennas have an inertia with a negative eigenvalue).
    for l in root.findall("link"):
        if l.get("name") in on_base:
            for e in l.findall("inertial"):
                l.remove(e)
    return pruned, ET.tostring(root, encoding="unicode"), chain, sorted(keep_links)


def flat(m):
    return [float(x) for x in np.asarray(m).reshape(-1)]


def main():
    urdf, base, tip, seed, count, out = sys.argv[1:7]
    mujoco_count = int(sys.argv[7]) if len(sys.argv) > 7 else 0
    text = open(urdf).read()
    pruned, pruned_mujoco, chain, links = prune(text, base, tip)
    model = pin.buildModelFromXML(pruned)
    data = model.createData()
    names = list(model.names)[1:]
    assert names == chain, (names, chain)
    rng = np.random.default_rng(int(seed))
    tip_id = model.getFrameId(tip, pin.BODY)
    frame_ids = {l: model.getFrameId(l, pin.BODY) for l in links}
    samples = []
    for _ in range(int(count)):
        q, qp = [], []
        for j in range(1, model.njoints):
            jm = model.joints[j]
            if jm.nq == 2:  # continuous: (cos, sin)
                t = rng.uniform(-np.pi, np.pi)
                q.append(t)
                qp += [np.cos(t), np.sin(t)]
            else:
                lo, hi = model.lowerPositionLimit[jm.idx_q], model.upperPositionLimit[jm.idx_q]
                t = rng.uniform(lo, hi)
                q.append(t)
                qp.append(t)
        qp = np.array(qp)
        v = rng.uniform(-2, 2, model.nv)
        a = rng.uniform(-3, 3, model.nv)
        tau = rng.uniform(-10, 10, model.nv)
        s = {"q": flat(q), "v": flat(v), "a": flat(a), "tau": flat(tau)}
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        s["frames"] = {l: flat(data.oMf[i].homogeneous) for l, i in frame_ids.items()}
        for ref, key in ((pin.LOCAL, "j_local"), (pin.WORLD, "j_world"), (pin.LOCAL_WORLD_ALIGNED, "j_lwa")):
            s[key] = flat(pin.computeFrameJacobian(model, data, qp, tip_id, ref))
        pin.forwardKinematics(model, data, qp, v, np.zeros(model.nv))
        pin.updateFramePlacements(model, data)
        s["djv_local"] = flat(pin.getFrameAcceleration(model, data, tip_id, pin.LOCAL).vector)
        s["djv_world"] = flat(pin.getFrameAcceleration(model, data, tip_id, pin.WORLD).vector)
        s["djv_lwa"] = flat(pin.getFrameClassicalAcceleration(model, data, tip_id, pin.LOCAL_WORLD_ALIGNED).vector)
        s["rnea"] = flat(pin.rnea(model, data, qp, v, a))
        m = pin.crba(model, data, qp)
        s["crba"] = flat(np.triu(m) + np.triu(m, 1).T)
        s["aba"] = flat(pin.aba(model, data, qp, v, tau))
        s["gravity"] = flat(pin.computeGeneralizedGravity(model, data, qp))
        s["nle"] = flat(pin.nonLinearEffects(model, data, qp, v))
        s["regressor"] = flat(pin.computeJointTorqueRegressor(model, data, qp, v, a))
        samples.append(s)
    params = [flat(model.inertias[j].toDynamicParameters()) for j in range(1, model.njoints)]
    result = {"pinocchio": pin.__version__, "joints": names, "tip": tip, "params": params, "samples": samples}
    if mujoco_count:
        import mujoco

        mj = mujoco.MjModel.from_xml_string(pruned_mujoco)
        md = mujoco.MjData(mj)
        assert mj.nv == model.nv, (mj.nv, model.nv)
        rows = []
        for s in samples[:mujoco_count]:
            md.qpos[:] = s["q"]
            md.qvel[:] = s["v"]
            mujoco.mj_forward(mj, md)
            full = np.zeros((mj.nv, mj.nv))
            mujoco.mj_fullM(mj, md, full)
            rows.append({"crba": flat(full), "nle": flat(md.qfrc_bias)})
        result["mujoco"] = {"version": mujoco.__version__, "samples": rows}
    with open(out, "w") as f:
        json.dump(result, f)


if __name__ == "__main__":
    main()
