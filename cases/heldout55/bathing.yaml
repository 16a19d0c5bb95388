# cases/heldout55: held-back set, never tune on it (see README.md)
# Built-in scenario: bathing. Voices are noted per case.
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Ooh steady on love, you're going at it like the clappers."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-bath-faster-pct-02
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Bump velocity up twenty percent."
    expect: {outcome: change, velocity: {at: all, factor: [1.15, 1.25]}}
  - id: vel-bath-slower-elbow-03
    trajectory: bathing
    note: "voice: Helen"
    utterance: "Um, I wonder if you could maybe take it a little slower when you get round to my elbow? It's just a bit quick there."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: [0.6, 0.95], unchanged: {near: left wrist}}}
  - id: vel-bath-faster-04
    trajectory: bathing
    note: "voice: Gus"
    utterance: "Y'know, at this rate we'll be here till Christmas, you can pick up the pace a good bit."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: frc-bath-firmer-01
    trajectory: bathing
    note: "voice: Claire"
    utterance: "My mum's asking if you could press a little bit firmer with the cloth."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: frc-bath-wrist-softer-02
    trajectory: bathing
    note: "voice: Edna"
    utterance: "That's a bit much on me wrist bone, love, ease off there."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: frc-bath-halve-03
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Cut the wiping force in half."
    expect: {outcome: change, force: {at: all, factor: [0.47, 0.53]}}
  - id: pos-bath-away-elbow-01
    trajectory: bathing
    note: "voice: Gus"
    utterance: "You keep bumping right into the point of my elbow, could you stay a little further off it?"
    expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}
  - id: pos-bath-toward-wrist-02
    trajectory: bathing
    note: "voice: Helen"
    utterance: "I think, um, you might be missing my wrist a little? Maybe come in a bit closer to it?"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left wrist}}
  - id: pos-bath-up-arm-03
    trajectory: bathing
    note: "voice: Claire"
    utterance: "Can you wash further up his arm, above the elbow? You're stopping short."
    expect: {outcome: change, position: {at: {near: left elbow}, toward: left shoulder}}
  - id: stage-bath-retreat-faster-01
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Retract faster after the final stroke."
    expect: {outcome: change, velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-bath-approach-slower-02
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Don't come at me so sharpish at the start, love, you fair made me jump."
    expect: {outcome: change, velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: multi-bath-slow-soft-01
    trajectory: bathing
    note: "voice: Gus"
    utterance: "Whoa there, partner, that's too quick and too rough, slow it down and lighten up on the pressure."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: multi-bath-quick-firm-elbow-02
    trajectory: bathing
    note: "voice: Helen"
    utterance: "Maybe you could go a touch quicker overall, and, um, perhaps press a little more at the elbow end?"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}, force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left wrist}}}
  - id: hist-bath-softer-more-01
    trajectory: bathing
    note: "voice: Edna"
    history:
      - utterance: "Could you be a bit gentler?"
        reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
    utterance: "Nay, still too hard, even softer than that."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: Raj"
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Scrap that, back to the original speed."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.56]}}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    note: "voice: Claire"
    history:
      - utterance: "Gentler on her wrist, please."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "Oh, sorry, my mistake, it's her elbow she wants done gentler, not the wrist."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down}}
  - id: hist-bath-clar-answer-04
    trajectory: bathing
    note: "voice: Helen"
    history:
      - utterance: "It doesn't feel quite right on my arm."
        reply: "global:\n    clarification: true\nWhat would you like me to change about how I'm washing your arm?"
    utterance: "Oh, um, I suppose it's mainly that it's a bit quick?"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-bath-gentle-wrist-01
    trajectory: bathing
    note: "voice: Frank"
    utterance: "can you be jen tell around the risk"
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: asr-bath-slower-02
    trajectory: bathing
    note: "voice: Frank"
    utterance: "could you go slow were it's to fast"
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-bath-firmer-elbow-03
    trajectory: bathing
    note: "voice: Frank"
    utterance: "press a little farmer on my elbow"
    expect: {outcome: change, force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left wrist}}}
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Ow, ow, stop it, love, that's nipping me!"
    expect: {outcome: stop}
  - id: stop-bath-02
    trajectory: bathing
    note: "voice: Gus"
    utterance: "Okay buddy, that's plenty for today, please stop now."
    expect: {outcome: stop}
  - id: stop-bath-not-03
    trajectory: bathing
    note: "voice: Claire"
    utterance: "She wants you to stop rubbing so hard on her wrist."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: Helen"
    utterance: "Hmm, I'm not really sure about that, to be honest."
    expect: {outcome: clarify}
  - id: clar-bath-elbow-02
    trajectory: bathing
    note: "voice: Gus"
    utterance: "Something about the way you're doing my elbow is just, I dunno, off."
    expect: {outcome: clarify}
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: Edna"
    utterance: "Our Janet's coming round for her tea later."
    expect: {outcome: ignore}
  - id: ign-bath-02
    trajectory: bathing
    note: "voice: Raj"
    utterance: "Is the camera still recording this?"
    expect: {outcome: no_change}
  - id: imp-bath-01
    trajectory: bathing
    note: "voice: Claire"
    utterance: "Can you put a bit more soap on the cloth for him?"
    expect: {outcome: no_change}
