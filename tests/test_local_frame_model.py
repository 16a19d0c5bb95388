"""The local interpreter's learned frame model: features, training, files, and how it is used.

The behaviour tests use small hand-made models (one made-up word), so they test the *use* of a
reading (rescue, overrule, ask-or-ignore) without depending on what the shipped model learned.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bridge_hri.cli.main import main
from bridge_hri.errors import CaseFileError
from bridge_hri.evaluation import frame_training as ft
from bridge_hri.evaluation.cases import load_cases
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context, Reply
from bridge_hri.interpret.factory import make_interpreter
from bridge_hri.interpret.local import LocalInterpreter
from bridge_hri.interpret.local import learned as ml
from bridge_hri.interpret.local.interpreter import frame_features

CASES = Path(__file__).resolve().parents[1] / "cases"


def model(word: str, outcome: str, effects: tuple[str, ...] = (), strength: float = 20.0
          ) -> ml.FrameModel:
    """A model that reads ``word`` as ``outcome`` (+ ``effects``) and anything else as unsure."""
    w_out = np.zeros((2, len(ml.OUTCOMES)))
    w_out[0, ml.OUTCOMES.index(outcome)] = strength
    w_eff = np.zeros((2, len(ml.EFFECTS)))
    w_eff[1, :] = -strength  # no effect unless the word is there
    for e in effects:
        w_eff[0, ml.EFFECTS.index(e)] = 2 * strength
    return ml.FrameModel([word], w_out, w_eff)


def reply(interp: LocalInterpreter, text: str, scene: str = "bathing") -> Reply:
    return interp.interpret(text, Context(load_scene(scene)))


# features ----------------------------------------------------------------------------------------
def test_features_mask_landmarks_and_say_what_the_rules_read() -> None:
    ctx = Context(load_scene("bathing"))
    wrist = frame_features("Gentler on my wrist.", ctx)
    elbow = frame_features("Gentler on my elbow.", ctx)
    assert wrist == elbow  # a place is a place: the model learns words, not landmarks
    assert "lm" in wrist and "wrist" not in wrist and "on_my" in wrist
    assert "#int" in wrist and "#r:for_down" in wrist and "#cue" in wrist
    chat = frame_features("Lovely weather today.", ctx)
    assert "#int" not in chat and not any(f.startswith("#r:") for f in chat)


# training and files ------------------------------------------------------------------------------
def test_training_learns_a_separable_toy_problem() -> None:
    exs = [ml.Example(("slow", "down"), "change", ("vel_down",)),
           ml.Example(("slow", "please"), "change", ("vel_down",)),
           ml.Example(("hard", "please"), "change", ("for_up",)),
           ml.Example(("hard", "more"), "change", ("for_up",)),
           ml.Example(("weather", "nice"), "ignore", ()),
           ml.Example(("weather", "cold"), "ignore", ())]
    m = ml.train(exs, min_count=2, l2=0.01, iters=400, step=0.1)
    assert set(m.vocab) == {"slow", "please", "hard", "weather"}  # each seen at least twice
    slow, hard, chat = m.read(["slow"]), m.read(["hard"]), m.read(["weather"])
    assert slow.outcome["change"] > 0.7 and slow.change_effects() == {"vel_down"}
    assert hard.change_effects() == {"for_up"}
    assert chat.outcome["ignore"] > 0.7
    with pytest.raises(ValueError, match="no examples"):
        ml.train([])


def test_save_and_load_round_trip(tmp_path: Path) -> None:
    m = model("zorp", "change", ("vel_down",))
    m.meta = {"sets": ["toy"], "cases": 1}
    path = tmp_path / "sub" / "frame.npz"
    m.save(path)
    back = ml.FrameModel.load(path)
    assert back.vocab == ("zorp",) and back.meta == {"sets": ["toy"], "cases": 1}
    assert back.read(["zorp"]).change_effects() == {"vel_down"}
    assert [p.name for p in path.parent.iterdir()] == ["frame.npz"]  # no temporary left over


# using a reading ---------------------------------------------------------------------------------
def test_rescue_acts_on_a_request_the_rules_do_not_know() -> None:
    rules = LocalInterpreter(learned=False)
    helped = LocalInterpreter(model=model("zorp", "change", ("vel_down",)))
    assert not reply(rules, "Could you zorp a bit?").changes
    r = reply(helped, "Could you zorp a bit?")
    assert r.changes and r.modification.velocity < 1.0 and r.modification.force == 1.0
    assert r.confidence < 0.8  # a model's guess: the hybrid router asks the LLM
    scoped = reply(helped, "Could you zorp near my elbow?").modification
    assert scoped.velocity == 1.0 and scoped.landmarks["left elbow"].velocity < 1.0


def test_rescue_never_acts_on_a_negated_or_impossible_request() -> None:
    helped = LocalInterpreter(model=model("than", "change", ("vel_up",)))
    assert not reply(helped, "No faster than this.").changes  # the rules read it as no request
    lost = LocalInterpreter(model=model("zorp", "change", ("for_down",)))
    r = reply(lost, "Zorp round my knee.")  # bathing has no knee
    assert not r.changes and r.clarification


def test_rescue_needs_a_place_for_a_move() -> None:
    helped = LocalInterpreter(model=model("zorp", "change", ("pos_toward",)))
    assert not reply(helped, "Zorp, please.").changes  # toward what?
    r = reply(helped, "Zorp my elbow, please.")
    assert r.changes and r.modification.landmarks["left elbow"].attract > 1.0


def test_overrule_turns_a_reading_round_only_when_sure() -> None:
    sure = LocalInterpreter(model=model("hurting", "change", ("for_down",)))
    r = reply(sure, "Harder, you're hurting me.")  # (a made-up model that reads pain as lighter)
    assert r.modification.force < 1.0
    unsure = LocalInterpreter(model=model("hurting", "change", ("for_down",), strength=1.0))
    assert reply(unsure, "Harder, you're hurting me.").modification.force > 1.0


def test_overrule_keeps_what_the_labels_cannot_say() -> None:
    helped = LocalInterpreter(model=model("except", "change", ("vel_down",)))
    m = reply(helped, "Slower, except at the elbow.").modification
    assert m.velocity < 1.0 and m.landmarks["left elbow"].velocity > 1.0


def test_ask_or_ignore_follows_a_sure_model() -> None:
    asks = LocalInterpreter(model=model("zorp", "clarify"))
    r = reply(asks, "Zorp.")
    assert r.clarification and r.sentence.endswith("?")
    ignores = LocalInterpreter(model=model("sure", "ignore"))
    rules = LocalInterpreter(learned=False)
    text = "Hmm, I'm not sure about this."
    assert reply(rules, text).clarification  # the rules ask ...
    r = reply(ignores, text)
    assert not r.clarification and not r.changes  # ... a sure model lets it pass


def test_names_and_the_shipped_model() -> None:
    assert make_interpreter("local").name == "local"
    rules = make_interpreter("local:rules")
    assert isinstance(rules, LocalInterpreter) and rules.model is None
    assert rules.name == "local:rules"
    shipped = ml.load_model()
    assert shipped is not None, "the package ships data/frame.npz"
    assert shipped.meta["cases"] > 5000 and "heldout" in shipped.meta["sets"]


def test_shipped_model_matches_its_training_sets() -> None:
    """The model was trained on exactly the listed sets as they are now, by the rules as they are.

    When this fails after a change to the cases or to the rule parser (whose reading is part of
    the features), retrain: ``bridge train-frame``.
    """
    dirs = ft.read_sets_file(CASES / "training-sets.txt")
    shipped = ml.load_model()
    assert shipped is not None
    assert sorted(d.name for d in dirs) == shipped.meta["sets"]
    assert ml.digest([f for d in dirs for f in ft.set_files(d)]) == shipped.meta["digest"], \
        "the training sets changed since the model was trained: run `bridge train-frame`"
    fresh = ft.train_sets(ft.load_sets(dirs), dirs)
    assert fresh.vocab == shipped.vocab, "the features changed: run `bridge train-frame`"
    np.testing.assert_allclose(fresh.w_out, shipped.w_out, atol=1e-3,
                               err_msg="run `bridge train-frame`")
    np.testing.assert_allclose(fresh.w_eff, shipped.w_eff, atol=1e-3,
                               err_msg="run `bridge train-frame`")


def test_held_back_sets_stay_out_of_training() -> None:
    listed = {d.name for d in ft.read_sets_file(CASES / "training-sets.txt")}
    for readme in CASES.glob("*/README.md"):
        text = readme.read_text()
        if text.startswith("# ") and "**Held back.**" in text:
            assert readme.parent.name not in listed, f"{readme.parent.name} is held back"


# labels, files and the command -------------------------------------------------------------------
def test_effect_labels_from_expectations(tmp_path: Path) -> None:
    f = tmp_path / "c.yaml"
    f.write_text("""\
cases:
  - {id: a, trajectory: bathing, utterance: "x", expect: {outcome: change,
     velocity: {at: all, factor: down}, position: {at: all, away_from: left elbow}}}
  - {id: b, trajectory: bathing, utterance: "y", expect: {outcome: change,
     force: {at: all, factor: [1.2, 2]}}}
  - {id: c, trajectory: bathing, utterance: "z", expect: {outcome: change,
     force: {at: all, factor: [0.9, 1.1]}}}
  - {id: d, trajectory: bathing, utterance: "w", expect: {outcome: clarify}}
""")
    got = [ft.effects(c.expect) for c in load_cases([f])]
    assert got == [("vel_down", "pos_away"), ("for_up",), (), ()]


def test_sets_file_errors_name_the_file_and_line(tmp_path: Path) -> None:
    (tmp_path / "one").mkdir()
    listing = tmp_path / "sets.txt"
    listing.write_text("# comment\none\nmissing\n")
    with pytest.raises(CaseFileError, match=r"sets\.txt:3: 'missing' is not a directory"):
        ft.read_sets_file(listing)
    listing.write_text("# nothing\n")
    with pytest.raises(CaseFileError, match="no training sets listed"):
        ft.read_sets_file(listing)
    with pytest.raises(CaseFileError, match="no case files"):
        ft.set_files(tmp_path / "one")


def test_train_frame_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for name in ("a", "b"):
        d = tmp_path / name
        d.mkdir()
        (d / "cases.yaml").write_text(f"""\
cases:
  - {{id: vel-{name}, trajectory: bathing, utterance: "Slower please {name}.",
     expect: {{outcome: change, velocity: {{at: all, factor: down}}}}}}
  - {{id: frc-{name}, trajectory: bathing, utterance: "Gentler please {name}.",
     expect: {{outcome: change, force: {{at: all, factor: down}}}}}}
  - {{id: ign-{name}, trajectory: bathing, utterance: "Nice day {name}.",
     expect: {{outcome: ignore}}}}
""")
    listing = tmp_path / "sets.txt"
    listing.write_text("a\nb\n")
    out = tmp_path / "frame.npz"
    assert main(["train-frame", "--sets", str(listing), "--out", str(out)]) == 0
    assert "6 cases from 2 sets" in capsys.readouterr().out
    m = ml.FrameModel.load(out)
    assert m.meta["sets"] == ["a", "b"] and m.meta["cases"] == 6
    assert main(["train-frame", "--sets", str(listing), "--cv", "2"]) == 0
    text = capsys.readouterr().out
    assert "rules alone:  6/6" in text and "rules + model:" in text
    assert main(["train-frame", "--sets", str(listing), "--cv", "5"]) == 2
    assert "--cv must be between 2 and" in capsys.readouterr().err


def test_reply_effects_read_a_modification() -> None:
    from bridge_hri.modification import LandmarkChange, Modification, WaypointChange
    mod = Modification(velocity=0.5, landmarks={"left wrist": LandmarkChange(attract=2.0)},
                       waypoints={3: WaypointChange(force=1.5)}, shift={"up": 0.02})
    assert ml.reply_effects(mod) == {"vel_down", "pos_toward", "for_up", "pos_dir"}
    assert ml.reply_effects(Modification()) == frozenset()


def test_confidence_falls_where_the_model_would_not_have_read_it_so() -> None:
    # the rules read a slow-down; a model sure that this is small talk makes the reply unsure
    # (so the hybrid router asks its LLM), a model that reads it alike leaves it sure
    doubted = reply(LocalInterpreter(model=model("zorp", "ignore")), "Slower, zorp.")
    backed = reply(LocalInterpreter(model=model("zorp", "change", ("vel_down",))), "Slower, zorp.")
    alone = reply(LocalInterpreter(learned=False), "Slower, zorp.")
    assert doubted.modification == backed.modification == alone.modification
    assert doubted.confidence < 0.8 <= backed.confidence <= alone.confidence
    assert reply(LocalInterpreter(model=model("zorp", "ignore")), "Stop.").confidence == 1.0
