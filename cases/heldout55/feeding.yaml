# cases/heldout55: held-back set, never tune on it (see README.md)
# Built-in scenario: feeding. Voices are noted per case.
cases:
  - id: vel-feed-faster-01
    trajectory: feeding
    note: "voice: Edna"
    utterance: "Eh, I'll be starved by the time that gets here, get a move on."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-feed-triple-02
    trajectory: feeding
    note: "voice: Raj"
    utterance: "Run it at three times the speed."
    expect: {outcome: change, velocity: {at: all, factor: [2.8, 3.05]}}
  - id: vel-feed-slower-mouth-03
    trajectory: feeding
    note: "voice: Claire"
    utterance: "Can you slow right down as you get to his mouth, he needs a second to open up."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: vel-feed-slightly-04
    trajectory: feeding
    note: "voice: Helen"
    utterance: "Could you perhaps go ever so slightly faster? Only if it's safe, of course."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: frc-feed-lips-softer-01
    trajectory: feeding
    note: "voice: Gus"
    utterance: "You're kinda jabbing that spoon against my lips, ease up on the push there."
    expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: frc-feed-bowl-firmer-02
    trajectory: feeding
    note: "voice: Claire"
    utterance: "Can you scoop with a bit more pressure in the bowl? There's hardly anything on the spoon for him."
    expect: {outcome: change, force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: frc-feed-gentler-03
    trajectory: feeding
    note: "voice: Helen"
    utterance: "I'd, um, rather it was a little gentler altogether, if that's okay?"
    expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}
  - id: pos-feed-toward-mouth-01
    trajectory: feeding
    note: "voice: Edna"
    utterance: "Bring it right up to me gob, love, I can't reach that far."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: pos-feed-back-off-02
    trajectory: feeding
    note: "voice: Gus"
    utterance: "Whoa, you're coming in awful close to my face there, back off a little."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: pos-feed-raise-03
    trajectory: feeding
    note: "voice: Raj"
    utterance: "Raise the spoon slightly at the mouth position."
    expect: {outcome: change, position: {at: {near: mouth}, direction: up}}
  - id: stage-feed-to-mouth-quicker-01
    trajectory: feeding
    note: "voice: Helen"
    utterance: "Maybe it could go a little quicker on the way up to my mouth? The scooping part is fine."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: [1.05, 1.6], unchanged: {near: bowl}}}
  - id: stage-feed-way-back-slower-02
    trajectory: feeding
    note: "voice: Claire"
    utterance: "On the way back from his mouth, slow down, he gets worried it'll drip on him."
    expect: {outcome: change, velocity: {at: [8, 15, 22], factor: down, unchanged: {near: bowl}}}
  - id: multi-feed-quicker-lips-01
    trajectory: feeding
    note: "voice: Gus"
    utterance: "Speed it up a little and go easier on my lips, would ya?"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: multi-feed-closer-unhurried-02
    trajectory: feeding
    note: "voice: Edna"
    utterance: "Come a bit closer to me mouth and don't rush it."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}, velocity: {at: all, factor: down}}
  - id: hist-feed-more-01
    trajectory: feeding
    note: "voice: Gus"
    history:
      - utterance: "Could you speed up a bit?"
        reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
    utterance: "Little more, that's still kinda poky."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.8]}}
  - id: hist-feed-undo-02
    trajectory: feeding
    note: "voice: Helen"
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Oh, no, sorry, that's too close, could you put it back how it was?"
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: hist-feed-clar-answer-03
    trajectory: feeding
    note: "voice: Claire"
    history:
      - utterance: "That's not how she likes it."
        reply: "global:\n    clarification: true\nWhat would she like me to change?"
    utterance: "She just finds it a bit slow getting the spoon to her."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: up}}
  - id: hist-feed-meant-mouth-04
    trajectory: feeding
    note: "voice: Raj"
    history:
      - utterance: "Go slower near the bowl."
        reply: "bowl:\n    velocity: 1/2.0\nI'm slowing down at the bowl."
    utterance: "Negative, I meant the mouth."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down}}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: Frank"
    utterance: "the spoon needs to come nearer my mouse i can't reach it"
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: asr-feed-soon-02
    trajectory: feeding
    note: "voice: Frank"
    utterance: "the soon is going to slow"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-feed-dental-03
    trajectory: feeding
    note: "voice: Frank"
    utterance: "be more dental at my lips"
    expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: Claire"
    utterance: "Stop! He's started coughing, stop!"
    expect: {outcome: stop}
  - id: stop-feed-02
    trajectory: feeding
    note: "voice: Edna"
    utterance: "That'll do me, love, you can stop now, I'm full."
    expect: {outcome: stop}
  - id: stop-feed-not-03
    trajectory: feeding
    note: "voice: Helen"
    utterance: "I'll let you know when I want you to stop, it's fine for now."
    expect: {outcome: no_change}
  - id: clar-feed-01
    trajectory: feeding
    note: "voice: Gus"
    utterance: "Ehh, I dunno about this."
    expect: {outcome: clarify}
  - id: clar-feed-mouth-02
    trajectory: feeding
    note: "voice: Helen"
    utterance: "It's, um, a bit awkward around my mouth?"
    expect: {outcome: clarify}
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: Edna"
    utterance: "Ooh, is this the apple crumble?"
    expect: {outcome: no_change}
  - id: ign-feed-02
    trajectory: feeding
    note: "voice: Gus"
    utterance: "My wife used to make the best applesauce in the whole county."
    expect: {outcome: ignore}
  - id: imp-feed-01
    trajectory: feeding
    note: "voice: Claire"
    utterance: "Can you warm it up a bit first? It looks cold."
    expect: {outcome: no_change}
