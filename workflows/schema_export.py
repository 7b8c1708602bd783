"""The JSON Schema of study files (``study schema``): :class:`workflows.study_schema.StudyFile` with its
pipeline entries as a discriminated union on ``step``, each kind's member carrying the options of its
step (the registry :func:`workflows.steps.options_models`, kind -> options model), so editors complete
and check every step's own options. Steps that parse their options themselves (no ``options_model``)
share one open member that checks ``name`` and ``step`` only.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import Field, create_model

from workflows.steps import options_models
from workflows.study_schema import MAX_STEPS, PipelineEntry, StepName, StudyFile


def _entry(kind: str, model: type) -> type:
    """The pipeline entry of ``kind``: ``name``, ``step: kind`` and the step's options."""
    return create_model(f"{kind.title().replace('_', '')}Step", __base__=model,
                        __doc__=f"A ``{kind}`` pipeline entry. {model.__doc__ or ''}".strip(),
                        name=(StepName, ...), step=(Literal[kind], Field(description="the step kind")))


def pipeline_entry_union() -> Any:
    """The discriminated union (on ``step``) of every built step's pipeline entry."""
    models = options_models()
    members = [_entry(kind, model) for kind, model in models.items() if model is not None]
    others = tuple(kind for kind, model in models.items() if model is None)
    if others:
        open_entry = create_model(      # PipelineEntry allows the options it does not know
            "OtherStep", __base__=PipelineEntry, __doc__="A pipeline entry of a step whose options are "
            "checked when the study is loaded.", step=(Literal[others], Field(description="the step kind")))
        members.append(open_entry)
    return Annotated[Union[tuple(members)], Field(discriminator="step")]  # noqa: UP007


def study_json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of study files, for editors (``study schema``)."""
    entries = list[pipeline_entry_union()]
    model = create_model("StudyFile", __base__=StudyFile, __doc__=StudyFile.__doc__,
                         pipeline=(Annotated[entries, Field(max_length=MAX_STEPS)] | None, None))
    schema = model.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "rotorstudy study file"
    return schema
