"""Cross-reference checks of a plan that the schema alone cannot make.

Every check reports where in the file the problem is and what to do about it, and all
problems are collected, so an integrator fixes a file in one pass instead of one error at a
time. Only a plan without meaning is refused (unknown names, a precedence cycle, in the
operations that always run or closed by one route choice: a cycle is never what a plan's
author meant, and quietly ruling a route out would change what the cell builds); what merely
never takes effect is a warning (`plan_warnings`).

An edge binds only when both of its operations run: an edge between two routes of one
group never does and is dropped; an operation's predecessors are those its chosen routes
leave, so one reached only through one route simply has none when another is chosen.
"""

from __future__ import annotations

import difflib
import itertools
from collections.abc import Iterable, Mapping

import networkx as nx

from plans.errors import PlanProblem
from plans.fixture_grasp import fixture_problems
from plans.model import OperationKind, Part, Plan

MAX_CYCLES_REPORTED = 5


def _unknown(kind: str, name: str, known: Iterable[str]) -> str:
    known = sorted(set(known))
    close = difflib.get_close_matches(name, known, n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else f" (known: {', '.join(known)})"
    return f"unknown {kind} {name!r}{hint}"


def _duplicates(names: list[str]) -> dict[str, list[int]]:
    seen: dict[str, list[int]] = {}
    for i, name in enumerate(names):
        seen.setdefault(name, []).append(i)
    return {n: idx for n, idx in seen.items() if len(idx) > 1}


def check_plan(plan: Plan, places: Iterable[str]) -> list[PlanProblem]:
    """All problems of `plan` against the cell's place names; empty when the plan is usable."""
    problems: list[PlanProblem] = []

    for name, idx in _duplicates([p.name for p in plan.parts]).items():
        for i in idx[1:]:
            problems.append(PlanProblem(f"parts[{i}].name", f"part {name!r} is defined twice"))
    for name, idx in _duplicates([o.id for o in plan.operations]).items():
        for i in idx[1:]:
            problems.append(
                PlanProblem(f"operations[{i}].id", f"operation {name!r} is defined twice")
            )
    for name, idx in _duplicates([g.group for g in plan.alternatives]).items():
        for i in idx[1:]:
            problems.append(
                PlanProblem(f"alternatives[{i}].group", f"group {name!r} is defined twice")
            )

    parts = plan.part_map
    for i, op in enumerate(plan.operations):
        where = f"operations[{i}]"
        part = parts.get(op.part)
        if part is None:
            problems.append(PlanProblem(f"{where}.part", _unknown("part", op.part, parts)))
        else:
            for field, value in (("orientation", op.orientation), ("turns_to", op.turns_to)):
                if value is not None and value not in part.orientations:
                    problems.append(
                        PlanProblem(
                            f"{where}.{field}",
                            f"part {part.name!r} has no orientation {value!r} "
                            f"(has: {', '.join(part.orientations)})",
                        )
                    )
        if op.kind is OperationKind.FLIP:
            if op.turns_to is None or op.orientation is None:
                problems.append(
                    PlanProblem(
                        where,
                        f"flip {op.id!r} needs both 'orientation' (before) and 'turns_to' (after)",
                    )
                )
            elif op.turns_to == op.orientation:
                problems.append(
                    PlanProblem(f"{where}.turns_to", f"flip {op.id!r} leaves the part as it was")
                )
        elif op.turns_to is not None:
            problems.append(
                PlanProblem(f"{where}.turns_to", f"only a flip changes orientation, not {op.kind}")
            )

    problems.extend(place_problems(plan, places))
    for origin, row in plan.costs.travel.times_s.items():
        if row.get(origin, 0.0) != 0.0:
            problems.append(
                PlanProblem(
                    f"costs.travel.times_s.{origin}.{origin}",
                    "the arm does not travel between two operations at one place: give 0 or "
                    "leave it out",
                )
            )

    op_ids = {o.id for o in plan.operations}
    graph: nx.DiGraph = nx.DiGraph()
    for i, chain in enumerate(plan.precedence):
        if len(chain) < 2:
            problems.append(
                PlanProblem(f"precedence[{i}]", "a precedence entry needs at least two operations")
            )
        for j, op_id in enumerate(chain):
            if op_id not in op_ids:
                problems.append(
                    PlanProblem(f"precedence[{i}][{j}]", _unknown("operation", op_id, op_ids))
                )
        for j, (a, b) in enumerate(itertools.pairwise(chain)):
            if a == b:
                problems.append(PlanProblem(f"precedence[{i}][{j + 1}]", f"{a!r} follows itself"))
            elif a in op_ids and b in op_ids:
                graph.add_edge(a, b, where=f"precedence[{i}][{j}]")

    route_of: dict[str, tuple[str, str]] = {}
    for i, group in enumerate(plan.alternatives):
        where = f"alternatives[{i}]"
        if not group.routes:
            problems.append(
                PlanProblem(f"{where}.routes", f"group {group.group!r} has no route to choose")
            )
        for route, members in group.routes.items():
            for j, op_id in enumerate(members):
                at = f"{where}.routes.{route}[{j}]"
                if op_id not in op_ids:
                    problems.append(PlanProblem(at, _unknown("operation", op_id, op_ids)))
                elif op_id in route_of:
                    g, r = route_of[op_id]
                    problems.append(
                        PlanProblem(
                            at,
                            f"operation {op_id!r} is already in route {g}.{r}; an operation "
                            "belongs to one route at most",
                        )
                    )
                else:
                    route_of[op_id] = (group.group, route)

    graph.remove_edges_from([(a, b) for a, b, _ in _never_effective(graph, route_of)])
    problems.extend(_cycles(plan, graph, route_of))
    return problems


def place_problems(plan: Plan, places: Iterable[str]) -> list[PlanProblem]:
    """The places the plan names (operations, travel times, start) that `places` lacks."""
    places = set(places)
    problems = [
        PlanProblem(f"operations[{i}].place", _unknown("place", op.place, places))
        for i, op in enumerate(plan.operations)
        if op.place not in places
    ]
    for origin, row in plan.costs.travel.times_s.items():
        for target in [origin, *row]:
            if target not in places:
                problems.append(
                    PlanProblem(f"costs.travel.times_s.{origin}", _unknown("place", target, places))
                )
    if plan.start.place not in places:
        problems.append(PlanProblem("start.place", _unknown("place", plan.start.place, places)))
    return problems


def cell_problems(
    plan: Plan, parts: Mapping[str, Part], places: Iterable[str]
) -> list[PlanProblem]:
    """What keeps a valid plan from being made on a cell that has models of `parts` (vision
    and grasp planning work from them), whose layout names `places` and whose fixture holds
    what the data sheet says (`plans.fixture_grasp`); empty: it can."""
    problems: list[PlanProblem] = []
    known = ", ".join(sorted(parts)) or "none"
    for i, part in enumerate(plan.parts):
        model = parts.get(part.name)
        if model is None:
            problems.append(
                PlanProblem(
                    f"parts[{i}].name",
                    f"this cell knows no part {part.name!r} (it knows: {known})",
                )
            )
        elif model.shape is not part.shape:
            problems.append(
                PlanProblem(
                    f"parts[{i}].shape",
                    f"part {part.name!r} is a {part.shape.value} here but a "
                    f"{model.shape.value} in this cell's model",
                )
            )
    # The fixture's check sizes the parts by their shape: only once they match the models.
    fixture = fixture_problems(plan) if not problems else []
    return problems + place_problems(plan, places) + fixture


def plan_warnings(plan: Plan) -> list[PlanProblem]:
    """What a usable plan holds that never takes effect: edges between sibling routes. The
    solver ignores them; the integrator should know."""
    graph, route_of = _effective_graph(plan)
    warnings = [
        PlanProblem(
            where,
            f"edge {a!r} -> {b!r} dropped: {a!r} (route {route_of[a][0]}.{route_of[a][1]}) and "
            f"{b!r} (route {route_of[b][0]}.{route_of[b][1]}) never both run, only one route "
            f"of group {route_of[a][0]!r} is chosen",
        )
        for a, b, where in _never_effective(graph, route_of)
    ]
    return warnings


def _effective_graph(plan: Plan) -> tuple[nx.DiGraph, dict[str, tuple[str, str]]]:
    graph: nx.DiGraph = nx.DiGraph()
    for i, chain in enumerate(plan.precedence):
        for j, (a, b) in enumerate(itertools.pairwise(chain)):
            if not graph.has_edge(a, b):
                graph.add_edge(a, b, where=f"precedence[{i}][{j}]")
    route_of = {
        op_id: (group.group, route)
        for group in plan.alternatives
        for route, members in group.routes.items()
        for op_id in members
    }
    return graph, route_of


def _never_effective(
    graph: nx.DiGraph, route_of: dict[str, tuple[str, str]]
) -> list[tuple[str, str, str]]:
    """Edges (a, b, where) between two routes of one group: they can never bind."""
    found = []
    for a, b, data in graph.edges(data=True):
        ra, rb = route_of.get(a), route_of.get(b)
        if ra and rb and ra[0] == rb[0] and ra[1] != rb[1]:
            found.append((a, b, str(data["where"])))
    return found


def _cycles(
    plan: Plan, graph: nx.DiGraph, route_of: dict[str, tuple[str, str]]
) -> list[PlanProblem]:
    """The cycles that bind: among the operations that always run, or in a route choice
    (named with the routes that close it)."""
    mandatory = graph.subgraph([n for n in graph if n not in route_of])
    named = [
        " -> ".join([*cycle, cycle[0]])
        for cycle in itertools.islice(nx.simple_cycles(mandatory), MAX_CYCLES_REPORTED + 1)
    ]
    if named:
        problems = [PlanProblem("precedence", f"cycle: {c}") for c in named[:MAX_CYCLES_REPORTED]]
        if len(named) > MAX_CYCLES_REPORTED:
            problems.append(PlanProblem("precedence", "more cycles not shown"))
        return problems
    choices = [[(g.group, r) for r in g.routes] for g in plan.alternatives]
    closed: list[str] = []
    for combo in itertools.product(*choices):
        chosen = set(combo)
        active = [n for n in graph if n not in route_of or route_of[n] in chosen]
        try:
            cycle = nx.find_cycle(graph.subgraph(active))
        except nx.NetworkXNoCycle:
            continue
        routes = ", ".join(f"{g}.{r}" for g, r in combo)
        ops = " -> ".join([*(a for a, _ in cycle), cycle[0][0]])
        closed.append(f"cycle: {ops} (with route choice {routes})")
    shown = [PlanProblem("precedence", text) for text in closed[:MAX_CYCLES_REPORTED]]
    if len(closed) > MAX_CYCLES_REPORTED:
        shown.append(PlanProblem("precedence", "more cycles not shown"))
    return shown
