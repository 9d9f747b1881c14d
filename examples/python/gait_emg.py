"""A notebook-style walk through musco from Python: read the bundled gait cycle, solve the
muscle redundancy problem, verify it by forward integration and plot activations against EMG.

Run from the repository root after the build (Debian's python3 sees NumPy, pandas and
matplotlib; see docs/python.md):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/gait_emg.py --output-dir out

The case is examples/rajagopal80_inverse.toml (80 muscles, rigid tendons, reserves of 1,
0.81–1.79 s); the EMG is data/rajagopal80/electromyography.sto (10 right-leg channels,
normalized). EMG has no absolute scale here: each channel is scaled to the peak of its
muscle's activation, as in Moco's example3DWalking, so the plots compare timing and shape.
"""

import argparse
import logging
import os
import pathlib

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402

import musco  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
# EMG channel → the model's muscle (right leg).
EMG_MUSCLES = {
    "soleus": "soleus_r", "gastrocnemius": "gasmed_r", "tibialis_anterior": "tibant_r",
    "medial_hamstrings": "semimem_r", "biceps_femoris": "bflh_r", "vastus_lateralis": "vaslat_r",
    "vastus_medius": "vasmed_r", "rectus_femoris": "recfem_r", "gluteus_maximus": "glmax2_r",
    "gluteus_medius": "glmed1_r",
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", default="gait_emg_output", help="where files go")
    args = parser.parse_args()
    out = pathlib.Path(args.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(level=logging.WARNING)

    # 1. The setup file's options as keyword arguments (paths relative to the file resolved).
    setup = musco.read_setup(ROOT / "examples" / "rajagopal80_inverse.toml")
    model = musco.Model(setup["model"])
    print(f"{model}: {len(model.muscles)} muscles, total max isometric force "
          f"{model.muscles['max_isometric_force'].sum():.0f} N")

    # 2. Solve, with a progress callback (a notebook would update a progress bar here).
    iterations = []
    solution = musco.inverse(**setup, progress=lambda info: iterations.append(info["objective"]))
    print(f"{solution}; objective terms {solution.objective_terms}")
    solution.write(out / "solution.sto", outputs=out / "outputs.sto")

    # 3. Verify by forward integration (CVODES and IDAS replays of the muscle dynamics).
    report = musco.verify(solution)
    report.write(out / "verify.json")
    worst = (report.activations["cvodes"] - report.activations["solution"]).abs().max().max()
    print(f"verification: {'pass' if report.passed else 'FAIL'}; worst CVODES activation "
          f"difference {worst:.2e}")
    for failure in report.failures:
        print(f"  {failure}")

    # 4. Activations against EMG, over the solved window.
    emg = musco.read_table(ROOT / "data" / "rajagopal80" / "electromyography.sto")
    emg = emg.loc[solution.table.index[0]:solution.table.index[-1]]
    activations = solution.activations
    fig, axes = plt.subplots(2, 5, figsize=(16, 6), sharex=True)
    for ax, (channel, muscle) in zip(axes.flat, EMG_MUSCLES.items()):
        a = activations[f"/forceset/{muscle}/activation"]
        ax.plot(a.index, a.to_numpy(), label=f"{muscle} activation")
        scale = a.max() / emg[channel].max()
        ax.plot(emg.index, emg[channel].to_numpy() * scale, "--", label=f"EMG (×{scale:.2g})")
        ax.set_title(channel)
        ax.set_ylim(0, 1)
        ax.legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "activations_vs_emg.png", dpi=80)
    print(f"wrote {out / 'solution.sto'}, {out / 'outputs.sto'}, {out / 'verify.json'}, "
          f"{out / 'activations_vs_emg.png'}")


if __name__ == "__main__":
    main()
