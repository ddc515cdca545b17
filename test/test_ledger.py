"""The ledger checks itself: every verdict turns when its evidence moves past its tolerance and
holds short of it, every reason names a measured quantity, one rule serves one kind of claim,
and the paper's contradicting claims are not both reproduced. Judged on the committed
reference run (``docs/studies``, read back from its CSVs: no simulation here), and the rules
on samples made up to sit on either side of their edges."""

import math

import pytest

from tlp_tether_sim import verdicts as V
from tlp_tether_sim.ledger import INPUT, ROW_VERDICTS, build_ledger, counts, write_ledger
from tlp_tether_sim.reference import DOCS, KNOWN_STALE, load_results
from tlp_tether_sim.studies import STATIC, STUDIES, UNDEFORMED

#: Every claim of the paper the ledger must hold, in its order (kept here, not read from the
#: code: a claim dropped from the ledger fails this list).
CLAIMS = """
method_initial_condition method_fourteen_nodes method_base_as_printed method_second_difference
method_virtual_work method_end_tension method_equal_area method_one_phase method_tons
method_anchor pm_peak table3_0B_max_total_stress table3_0B_max_abs_axial_displacement
table3_0B_max_abs_transverse_displacement table3_5B_max_total_stress
table3_5B_max_abs_axial_displacement table3_5B_max_abs_transverse_displacement
table3_10B_max_total_stress table3_10B_max_abs_axial_displacement
table3_10B_max_abs_transverse_displacement table3_15B_max_total_stress
table3_15B_max_abs_axial_displacement table3_15B_max_abs_transverse_displacement
table3_20B_max_total_stress table3_20B_max_abs_axial_displacement
table3_20B_max_abs_transverse_displacement table3_25B_max_total_stress
table3_25B_max_abs_axial_displacement table3_25B_max_abs_transverse_displacement
table3_30B_max_total_stress table3_30B_max_abs_axial_displacement
table3_30B_max_abs_transverse_displacement table3_35B_max_total_stress
table3_35B_max_abs_axial_displacement table3_35B_max_abs_transverse_displacement
table3_50B_max_total_stress table3_50B_max_abs_axial_displacement
table3_50B_max_abs_transverse_displacement table3_100B_max_total_stress
table3_100B_max_abs_axial_displacement table3_100B_max_abs_transverse_displacement
lab_transverse_falls lab_axial_falls lab_stress_falls_rises lab_stress_minimum
lab_geometric_then_elongation lab_axial_frequency lab_high_frequency pretension_share
section_ea section_ei section_mass hs_about_vertical hs_transverse hs_stress table6_Hs=9m
table6_Hs=12m table6_Hs=15m table6_Hs=20m hs_below_yield hs_axial_steady hs_axial_from_tension
psd_axial_395 psd_transverse_0366 psd_fundamentals zero_axial_negative zero_growth
zero_stress_growth tension_stabilises zero_bending_dominates axial_stress_rises_slightly
table7_T=0t_bending table7_T=0t_total table7_T=1562.5t_bending table7_T=1562.5t_total
table7_T=3125t_bending table7_T=3125t_total table7_T=4687.5t_bending table7_T=4687.5t_total
more_cycles_under_tension axial_positive_1562 displacements_fall_1562 v_1562 u_1562
cycles_v_1562 cycles_u_1562 v_3125 u_doubles cycles_v_3125 cycles_u_same stress_3125_text
below_yield_all bending_falls total_falls_rises total_rises psd_axial_pair psd_axial_4hz
psd_transverse_pair psd_transverse_all modes_rise v_falls_from_zero abs_u_falls_rises
v_rises_at_high_tension feedback_bound feedback_lowers_v feedback_raises_u harmonic_v_same
harmonic_axial_affected harmonic_heave_falls harmonic_surge_unaffected
""".split()


@pytest.fixture(scope="module")
def rows():
    return build_ledger(load_results(DOCS))


@pytest.fixture(scope="module")
def by_key(rows):
    return {r.key: r for r in rows}


def _parts(c):
    """A comparison and, for a claim of several parts, each part."""
    return [c] + [p for q in getattr(c, "parts", ()) for p in _parts(q)]


def test_the_ledger_has_every_claim_once_with_a_verdict_and_the_counts(rows):
    assert [r.key for r in rows] == CLAIMS
    results, methods = [r for r in rows if not r.method], [r for r in rows if r.method]
    assert {r.verdict for r in results} <= set(V.VERDICTS) | {INPUT}
    assert {r.verdict for r in methods} <= set(V.METHOD_VERDICTS)
    c, m = counts(results), counts(methods)
    md = (DOCS / "ledger.md").read_text()
    assert (f"**{len(results)} result claims: {c[V.REPRODUCED]} reproduced, "
            f"{c[V.NOT_REPRODUCED]} not reproduced, {c[V.NOT_REPRODUCIBLE]} not reproducible, "
            f"{c[V.UNDECIDED]} undecided, {c[INPUT]} input. {len(methods)} method "
            f"statements: {m[V.MATERIAL]} material") in md
    assert md.count("\n| ") == len(rows) + 4  # two tables: heading, rule, a line per claim
    assert set(counts(rows)) == set(ROW_VERDICTS)


@pytest.mark.parametrize("key", CLAIMS)
def test_each_verdict_turns_past_its_tolerance_and_holds_short_of_it(by_key, key):
    row = by_key[key]
    for start, judged in row.judged.items():
        checks = _parts(judged.comparison) + ([judged.contradiction] if judged.contradiction
                                              else [])
        for c in checks:
            past, short = c.flipped(), c.held()
            if past is None and all(not any(x.values) for x in c.samples()):
                continue  # no run finished, or every value is zero: nothing to move
            if past is None:  # a part whose evidence cannot move its verdict: not the claim's
                assert c is not judged.comparison or row.verdict == INPUT, (start, c.rule())
                continue
            assert past.verdict() != c.verdict(), (start, c.rule(), c.fails_if())
            if short is not None:  # None: the evidence sits on the edge
                assert short.verdict() == c.verdict(), (start, c.rule(), c.fails_if())
    # the row's own verdict turns: its comparison moved past its edge, or the contradiction
    j = row.judged.get(row.decisive or STATIC, next(iter(row.judged.values())))
    if row.verdict == INPUT or all(not any(x.values) for x in j.comparison.samples()):
        return
    moved = (V.Judged(j.comparison, j.contradiction.flipped()) if row.verdict ==
             V.NOT_REPRODUCIBLE else V.Judged(j.comparison.flipped(), j.contradiction))
    assert moved.verdict() != row.verdict, row.fails_if
    assert "nothing within reach" not in row.fails_if


@pytest.mark.parametrize("key", CLAIMS)
def test_every_reason_names_a_measured_quantity(by_key, key):
    r = by_key[key].reason
    assert r.quantities, key
    for q in r.quantities:
        assert q.text in r.text, (key, q.text)
        assert math.isfinite(q.value), (key, q.name)


def test_one_rule_for_one_kind_of_claim(rows):
    rules = {}
    for row in rows:
        for judged in row.judged.values():
            for c in _parts(judged.comparison):
                tol = getattr(c, "tolerance", None)
                if isinstance(c, V.Arithmetic):
                    assert tol == V.ARITHMETIC_TOLERANCE, row.key
                elif tol is not None:
                    assert tol == V.VALUE_TOLERANCE, row.key
                # every comparison of a kind states the same rule, up to its bound's value
                if c.kind != "all":
                    rules.setdefault(c.kind, set()).add(c.rule().split(":")[0])
        if row.method:
            assert row.kind == "effect", row.key
    assert all(len(v) == 1 for v in rules.values()), rules
    assert V.SPREAD_FACTOR == 2.0  # the documented spread of a decided difference


def test_the_papers_contradicting_claims_are_not_both_reproduced(by_key):
    pairs = {(r.key, k) for r in by_key.values() for k in r.contradicts}
    assert len(pairs) >= 6
    for a, b in pairs:
        assert a in by_key[b].contradicts, (a, b)  # each names the other
        assert {by_key[a].verdict, by_key[b].verdict} != {V.REPRODUCED}, (a, b)


def test_the_verdict_uses_the_paper_start_where_the_paper_states_it(rows, by_key):
    for r in rows:
        if r.key.startswith(("table3_", "lab_")):
            assert r.decisive == UNDEFORMED, r.key
        elif r.key.startswith(("table6_", "table7_", "hs_", "zero_", "feedback_")):
            assert r.decisive == STATIC, r.key
        if r.decisive:
            assert set(r.verdicts) == {STATIC, UNDEFORMED} and all(r.ours.values()), r.key
    for name, make in STUDIES.items():
        study = make()
        assert isinstance(study.trends, dict)  # trends addressed by name, not by position
        assert study.decisive_start == (UNDEFORMED if study.preset == "lab_beam" else STATIC)


def test_the_verdicts_that_arithmetic_decides(by_key):
    assert by_key["pretension_share"].verdict == V.REPRODUCED
    for key in ("table6_Hs=9m", "table7_T=1562.5t_total", "table7_T=4687.5t_total",
                "stress_3125_text", "below_yield_all", "total_falls_rises"):
        assert by_key[key].verdict == V.NOT_REPRODUCIBLE, key
    assert "T/A at 4687.5 t [MPa] 503" in by_key["table7_T=4687.5t_total"].reason.text
    assert by_key["psd_axial_395"].verdict == INPUT == by_key["psd_axial_4hz"].verdict
    assert by_key["method_tons"].verdict == V.IMMATERIAL


# ---- the rules on made-up evidence -----------------------------------------------------------
def _s(values, seeds=(1, 2, 3), step=0.0, resolution=0.0, name="x at a"):
    return V.Sample.of(name, "m", values, seeds, step, resolution)


def test_value_rule_band_step_and_resolution():
    ours = _s([1.0, 1.1, 1.2])
    assert V.Value(1.3, ours).verdict() == V.REPRODUCED  # 1.2 x 1.1 = 1.32
    assert V.Value(1.33, ours).verdict() == V.NOT_REPRODUCED
    assert V.Value(1.3, _s([1.0, 1.1, 1.2], step=0.05)).verdict() == V.UNDECIDED
    assert V.Value(0.5, _s([1.0], seeds=(), resolution=0.7)).verdict() == V.UNDECIDED


def test_trend_rule_pairs_the_seeds_and_needs_every_step_decided():
    a, b = _s([1.0, 2.0, 3.0]), _s([1.1, 2.1, 3.1])  # the same sea: a sure rise of 0.1
    assert V.Trend("rises", (a, b)).verdict() == V.REPRODUCED
    noisy = _s([1.3, 1.9, 3.0])  # mean rise 0.067, paired differences 0.3, -0.1, 0
    assert V.Trend("rises", (a, noisy)).verdict() == V.UNDECIDED
    assert V.Trend("falls", (a, b)).verdict() == V.NOT_REPRODUCED
    c = _s([0.9, 1.9, 2.9])
    assert V.Trend("falls_then_rises", (b, a, b)).verdict() == V.REPRODUCED
    assert V.Trend("falls_then_rises", (c, a, b)).verdict() == V.NOT_REPRODUCED


def test_steady_bound_location_effect_arithmetic_rules():
    a, b = _s([1.0, 2.0, 3.0]), _s([1.05, 2.05, 3.05])
    assert V.Steady((a, b)).verdict() == V.REPRODUCED  # 2.5 % of the mean
    assert V.Steady((a, b), steady=False).verdict() == V.NOT_REPRODUCED
    assert V.Bound(a, 3.5, "<").verdict() == V.REPRODUCED
    assert V.Bound(a, 2.5, "<").verdict() == V.UNDECIDED
    assert V.Bound(a, 0.5, "<").verdict() == V.NOT_REPRODUCED
    low = _s([0.5, 1.5, 2.5])
    assert V.Location(("a", "b", "c"), (a, low, b), ("b",)).verdict() == V.REPRODUCED
    assert V.Location(("a", "b", "c"), (a, low, b), ("a",)).verdict() == V.NOT_REPRODUCED
    assert V.Effect(_s([1.2, 2.4, 3.6]), a).verdict() == V.MATERIAL
    assert V.Effect(_s([1.01, 2.02, 3.03]), a).verdict() == V.IMMATERIAL
    assert V.Arithmetic(100.0, 100.4, "x").verdict() == V.REPRODUCED
    assert V.Arithmetic(100.0, 100.6, "x").verdict() == V.NOT_REPRODUCIBLE
    k = V.Contradiction(84.6, 167.7, ">", "T/A")
    assert V.Judged(V.Value(84.6, _s([170.0, 171.0, 172.0])), k).verdict() == \
        V.NOT_REPRODUCIBLE
    assert k.flipped().verdict() == V.NOT_REPRODUCED


def test_the_studies_ledger_and_reference_modules_import_without_a_cycle():
    """verdicts <- studies <- ledger <- reference, function-level imports included."""
    import ast
    from pathlib import Path

    import tlp_tether_sim

    root = Path(tlp_tether_sim.__file__).parent
    ours = ("verdicts", "studies", "ledger", "reference", "convergence")
    graph = {}
    for name in ours:
        deps = set()
        for node in ast.walk(ast.parse((root / f"{name}.py").read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                deps |= {node.module.split(".")[0]} if node.module else \
                    {a.name for a in node.names}
        graph[name] = deps & set(ours)
    assert graph == {"verdicts": set(), "studies": {"verdicts"}, "convergence": set(),
                     "ledger": {"convergence", "studies", "verdicts"},
                     "reference": {"convergence", "ledger", "studies"}}


def test_no_row_reads_a_column_known_to_be_stale(rows, tmp_path):
    """The metrics of ``reference.KNOWN_STALE`` moved after the committed runs were made: the
    ledger must not rest on them. Doubled in every run, they leave every row as it was."""
    if not KNOWN_STALE:
        pytest.skip("no committed run is known to be stale (reference.KNOWN_STALE is empty)")
    def ledger_with_doubled(columns, name):
        results = load_results(DOCS)
        for study, metric in columns:
            for run in results[study].runs + results[study].refined:
                run[metric] *= 2.0
        (tmp_path / name).mkdir()
        write_ledger(tmp_path / name, build_ledger(results), seeds=3)
        return (tmp_path / name / "ledger.csv").read_text()

    (tmp_path / "committed").mkdir()
    write_ledger(tmp_path / "committed", rows, seeds=3)
    committed = (tmp_path / "committed" / "ledger.csv").read_text()
    assert ledger_with_doubled(KNOWN_STALE, "stale") == committed
    # the same move of a column the ledger reads shows
    read = {(study, "max_total_stress") for study, _ in KNOWN_STALE}
    assert ledger_with_doubled(read, "read") != committed
