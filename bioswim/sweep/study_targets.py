"""A study file's claim, value, figure and table functions checked at plan time, before anything runs.

Each `_target_` must import, and its arguments must bind to the function's signature (after the summary, or
a figure's records and path, that bioswim passes first), so that a misspelt function or argument is exit 2 with
one line, not a traceback after hours of runs.
"""

from __future__ import annotations

import inspect
import typing
from pathlib import Path

from pydantic import PydanticSchemaGenerationError, TypeAdapter, ValidationError

from bioswim.config import import_target
from bioswim.errors import ConfigError
from bioswim.sweep.study_spec import Callable_, StudySpec

PASSED_FIRST = {"check": 1, "measure": 1, "table": 1, "plot": 2}  # summary; or a figure's records and path


def study_callables(spec: StudySpec) -> list[tuple[str, str, Callable_]]:
    """Every function the study names: (where in the file, kind, the callable), in the file's order."""
    named = [(f"claims[{i}] ({claim.id}).check", "check", claim.check) for i, claim in enumerate(spec.claims)]
    named += [(f"values[{i}] ({value.id}).measure", "measure", value.measure) for i, value in enumerate(spec.values)]
    named += [(f"figures[{i}] ({figure.file}).plot", "plot", figure.plot) for i, figure in enumerate(spec.figures)]
    named += [(f"tables[{i}]", "table", table) for i, table in enumerate(spec.tables)]
    return named


def check_targets(spec: StudySpec, path: Path) -> None:
    """Refuse (ConfigError) a target that does not import or arguments that its signature does not take."""
    for where, kind, callable_ in study_callables(spec):
        try:
            function = import_target(callable_.target)
        except ConfigError as exc:
            raise ConfigError(f"study file {path}: {where}: {exc}") from None
        if not callable(function):
            raise ConfigError(f"study file {path}: {where}: _target_={callable_.target!r} is not a function")
        try:
            signature = inspect.signature(function)
        except (TypeError, ValueError):
            continue  # a builtin without a signature: nothing to check its arguments against
        check_arguments(signature, callable_, PASSED_FIRST[kind], f"study file {path}: {where}")
        check_argument_types(function, callable_, f"study file {path}: {where}")


def check_arguments(signature: inspect.Signature, callable_: Callable_, passed_first: int, where: str) -> None:
    """Refuse an argument the signature does not take, then one it needs and is not given."""
    parameters = signature.parameters
    allowed = list(parameters)[passed_first:]
    takes_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values())
    unknown = sorted(set(callable_.kwargs()) - set(allowed))
    if unknown and not takes_any:
        raise ConfigError(
            f"{where}: unknown argument {', '.join(unknown)} of {callable_.target}; allowed: {', '.join(allowed)}"
        )
    try:
        signature.bind(*([None] * passed_first), **callable_.kwargs())
    except TypeError as exc:
        raise ConfigError(f"{where}: {callable_.target}: {exc}; its arguments: {', '.join(allowed)}") from None


def check_argument_types(function, callable_: Callable_, where: str) -> None:
    """Refuse an argument whose value does not fit the function's annotation (`by: gait` for `by: list[str]`)."""
    try:
        hints = typing.get_type_hints(function, include_extras=True)
    except (NameError, TypeError):  # an annotation that does not resolve here: nothing to check against
        return
    for name, value in callable_.kwargs().items():
        if name not in hints:
            continue
        try:
            TypeAdapter(hints[name]).validate_python(value)
        except PydanticSchemaGenerationError:
            continue  # a type pydantic cannot check
        except ValidationError as exc:
            shown = str(hints[name]).replace("typing.", "")
            reason = exc.errors()[0]["msg"]
            raise ConfigError(f"{where}: {name}={value!r}: {reason}; {callable_.target} takes {shown}") from None
