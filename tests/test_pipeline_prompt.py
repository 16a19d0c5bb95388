"""The prompt keeps every rule of the paper's appendix, and lays itself out for prefix caching."""

from __future__ import annotations

import pytest

from bridge_hri.files import load_scene
from bridge_hri.interpret import prompt
from bridge_hri.interpret.base import Context, Exchange, Reply
from bridge_hri.modification import LandmarkChange, Modification
from bridge_hri.scene import Scene

# rule -> phrases that must be in the fixed prompt (one rule of issue 3 / the appendix each)
RULE_KEYWORDS = {
    "output format": ["```yaml", "waypoint [number]:", "global:", "[landmark name]:",
                      "clarification: true | false", "stop: true | false"],
    "multipliers mean": ["multiplier relative to the current value", "always > 0",
                         "greater than 1.0", "between 0.0 and 1.0", "1/2.0",
                         "1.0 means no change"],
    "default 2 / half": ["2.0 (double)", "1/2.0 (half)"],
    "bound of 3": ["around 3.0", "1/3.0"],
    "graded modifiers": ["a little", "slightly", "a lot", "way too", "much more"],
    "three scopes": ["Landmarks:", "Global:", "Local waypoints:"],
    "attract": ["attract > 1.0", "attract < 1.0", "repel"],
    "group words": ['"arm"', '"leg"'],
    "global by default": ["default to global unless"],
    "no local and global of one quantity": ["do not apply both a local and a", "global change"],
    "explicit stop only": ["explicitly says \"stop\"", '"stop here"', "positional"],
    "recognition errors": ["speech-to-text", "misrecognized", "best-effort guess"],
    "irrelevant utterances": ["Irrelevant utterances", "ignore it", "I'm happy today"],
    "trajectory stage": ["approaching", "contact", "retreating"],
    "unclear -> open question": ["clarification: true", "open-ended clarifying question",
                                 "Do not hint at possible parameters",
                                 "name that landmark in the question"],
    "more / less": ["a little more", "amplifying", "same parameter"],
    "undo": ["Undo", "reciprocal"],
    "up/down anatomy": ["distal to proximal", "lower to upper", "immediately above or below",
                        "attraction change"],
    "only changed fields": ["Only include the waypoints, landmarks and fields that change",
                            "nothing with a value of 1.0", "output nothing"],
    "one concise sentence": ["one very concise", "sentence", "Do not explain or justify"],
    "shift": ["shift:", "0.02", "0.01", "0.04", "directions listed"],
    "valid landmark names only": ["only valid landmark names"],
    "landmarks over waypoints": ["Prefer one landmark entry over many waypoint"],
    "side from the trajectory": ["which side", "the side the trajectory visits"],
}


@pytest.mark.parametrize("rule", sorted(RULE_KEYWORDS))
def test_fixed_prompt_keeps_rule(rule: str) -> None:
    text = " ".join(prompt.SYSTEM_PROMPT.split())  # line breaks do not matter
    for phrase in RULE_KEYWORDS[rule]:
        assert phrase in text, f"rule '{rule}': missing {phrase!r}"


def test_fixed_part_is_first_and_scene_independent() -> None:
    a = prompt.messages("Go slower.", Context(load_scene("bathing")))
    b = prompt.messages("Higher up.", Context(load_scene("table-wiping")))
    assert a[0].role == "system" and a[0] == b[0]
    for name in ("left wrist", "coffee mug", "laptop"):  # no scene data in the fixed part
        assert name not in prompt.SYSTEM_PROMPT


def test_dynamic_part_order_and_content(line_scene: Scene) -> None:
    hist = (Exchange("Go faster.", Reply(Modification(velocity=2.0), "Twice as fast.")),)
    user = prompt.messages("A bit more.", Context(line_scene, hist))[1].content
    i_sketch = user.index("waypoint 1:\n    nearest landmark: left wrist")
    i_lms = user.index("left wrist, left elbow")
    i_hist = user.index('"Go faster."')
    i_utt = user.index("A bit more.")
    assert i_sketch < i_lms < i_hist < i_utt
    assert "velocity: 2.0" in user and "Twice as fast." in user
    assert user.rstrip().endswith("A bit more.")


def test_landmarks_come_from_the_scene() -> None:
    user = prompt.messages("Wipe around the mug.", Context(load_scene("table-wiping")))[1].content
    assert "coffee mug, plate, laptop, flower vase" in user
    assert "left wrist" not in user


def test_only_the_frame_directions_are_offered(line_scene: Scene) -> None:
    body = prompt.messages("x", Context(load_scene("bathing")))[1].content
    assert "Directions available for a shift: up, down\n" in body
    table = prompt.messages("x", Context(load_scene("table-wiping")))[1].content
    assert "up, down, left, right, forward, back" in table
    line = prompt.messages("x", Context(line_scene))[1].content
    assert "up, down, left, right\n" in line


def test_history_shows_the_reply_in_wire_format(line_scene: Scene) -> None:
    reply = Reply(Modification(landmarks={"left wrist": LandmarkChange(attract=0.5)}),
                  "Moving away from your wrist.", raw="prose ```yaml ... whatever")
    text = prompt.exchange_text(Exchange("Away from my wrist.", reply))
    assert "```yaml\nleft wrist:\n    attract: 1/2.0\n```" in text
    assert prompt.exchange_text(None) == "(none)"


def test_second_stage_prompt_is_short_and_holds_question_answer_sketch(
        line_scene: Scene) -> None:
    q = "What would you like me to change at your wrist?"
    hist = (Exchange("My wrist feels odd.", Reply(Modification(clarification=True), q)),)
    ctx = Context(line_scene, hist, pending_question=q)
    msgs = prompt.clarification_messages("Press more gently there.", ctx)
    text = "\n".join(m.content for m in msgs)
    assert q in text and "Press more gently there." in text and "My wrist feels odd." in text
    assert "waypoint 5:\n    nearest landmark: left elbow" in text
    assert "left wrist, left elbow" in text
    assert len(msgs[0].content) < len(prompt.SYSTEM_PROMPT) / 3


def test_reask_appends_the_bad_reply_and_the_error() -> None:
    first = prompt.messages("x", Context(load_scene("bathing")))
    again = prompt.reask_messages(first, "left knee:\n  force: 2.0", "'left knee': not a landmark")
    assert again[:2] == first and again[2].role == "assistant"
    assert "not a landmark" in again[3].content
