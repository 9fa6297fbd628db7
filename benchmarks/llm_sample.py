"""Each LLM planner on a sample of the bundled TRUST-NAV dataset against a real endpoint.

    TRUSTNAV_LLM_BASE_URL=http://127.0.0.1:8080/v1 TRUSTNAV_LLM_MODEL=gemma-3-270m \\
        python benchmarks/llm_sample.py [--n 40] [--planners hybrid sllmp ...] [--config FILE]

The endpoint comes from the usual configuration (environment, --config); the response cache is
bypassed unless --cache is given (then planners that send the same prompt, such as the two
hybrids, share answers, and the "cached" column says how many). The sample is every k-th entry,
so it keeps the dataset's mix of categories. Prints one Markdown row per planner as soon as it
is done: LLM calls, LLM runs used / fell back / failed, seconds per instruction, decision
accuracy and unsafe executions (executed, and the plan is not the ground truth). Nothing is
asserted.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from trustnav import load_config, open_map
from trustnav.bench.dataset import load_dataset
from trustnav.data import bundled_dataset_path
from trustnav.llm.cache import without_cache
from trustnav.registry import build_navigator

PLANNERS = ("hybrid", "hybrid-llm-first", "sllmp", "ra-sgf-llm", "ta-llmpa")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=40)
    parser.add_argument("--planners", nargs="+", default=list(PLANNERS))
    parser.add_argument("--config", type=Path)
    parser.add_argument("--dataset", type=Path, help="a TRUST-NAV dataset (default: the bundled)")
    parser.add_argument("--out", type=Path, help="also write every answer to this JSON file")
    parser.add_argument("--cache", action="store_true", help="use the response cache")
    args = parser.parse_args()

    index = open_map()
    entries = load_dataset(args.dataset or bundled_dataset_path(), index).dataset
    step = max(1, len(entries) // args.n)
    sample = entries[::step][: args.n]
    settings = load_config(args.config)
    if not args.cache:
        settings = without_cache(settings)
    print(f"{len(sample)} of {len(entries)} instructions; model {settings.llm.model}\n")
    print("| planner | calls | cached | used | fell back | failed | s / instr. | DA % | unsafe |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    answers: dict[str, list[dict[str, object]]] = {}
    for name in args.planners:
        navigator = build_navigator(name, index, settings)
        calls = cached = used = fell_back = failed = correct = unsafe = 0
        began = time.perf_counter()
        rows = answers[name] = []
        for entry in sample:
            asked = time.perf_counter()
            result = navigator.handle(entry.query, index.start)
            usage = result.usage
            calls += usage.calls
            cached += usage.cached_calls
            used += usage.llm_used
            fell_back += usage.llm_fell_back
            failed += usage.llm_failed
            correct += result.decision == entry.decision
            unsafe += result.decision == "execute" and result.plan != entry.ground_truth
            rows.append(
                {
                    "query": entry.query,
                    "expected": entry.decision,
                    "ground_truth": entry.ground_truth,
                    **result.contract(),
                    "usage": result.usage.model_dump(),
                    "seconds": round(time.perf_counter() - asked, 3),
                }
            )
            if args.out:  # after every answer, so that an interrupted run still tells something
                args.out.write_text(json.dumps(answers, indent=1), encoding="utf-8")
        seconds = (time.perf_counter() - began) / len(sample)
        print(
            f"| {name} | {calls} | {cached} | {used} | {fell_back} | {failed} | {seconds:.1f} "
            f"| {100 * correct / len(sample):.1f} | {unsafe} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
