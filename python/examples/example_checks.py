"""What the example scripts share: their checks' report and the MPC's failed steps."""


def failed_steps(statuses):
    """The MPC steps whose solve failed (a failed line search or a singular system)."""
    return float(sum(1 for s in statuses if s.startswith("failed") or s == "singular"))


def report(checks):
    """Prints each ``(name, value, bound)`` check as pass/FAIL; True when all pass."""
    passed = True
    for name, value, bound in checks:
        ok = value <= bound
        passed &= ok
        print(f"{'pass' if ok else 'FAIL'}  {name}: {value:.3e} <= {bound:g}")
    return passed


def markdown(checks):
    """The checks as a Markdown table (check, measured, bound, pass/FAIL), as the book shows them."""
    rows = ["| check | measured | bound | |", "|---|---|---|---|"]
    for name, value, bound in checks:
        rows.append(f"| {name} | {value:.3e} | ≤ {bound:g} | {'pass' if value <= bound else 'FAIL'} |")
    return "\n".join(rows) + "\n"
