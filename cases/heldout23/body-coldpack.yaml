# cases/heldout23: held-back set, never tune on it (see README.md)
# Scene: a cold pack glided over the right knee, then the right ankle (leg on a footstool).
# The scene has a frame (speaker's left / forward / up), so directional shifts apply.
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Could you move it about a bit slower? It keeps making me jump."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "You can whizz it round a lot quicker than that, love, I won't break."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Slow right down when you get to the knee, it's very tender there."
    expect:
      outcome: change
      velocity: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: vel-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "On the ankle you could speed up a touch, it's not as bad as the knee."
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: up, unchanged: {near: right knee}}
  # --- force ----------------------------------------------------------------------------------
  - id: frc-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Don't push it down on me so hard, it's heavy enough as it is."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Hold it on a little firmer, I can hardly feel the cold through it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Much lighter on the ankle please, that's the one I went over on."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: frc-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "You can lean on my knee a bit more than that, it actually helps."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: up, unchanged: {near: right ankle}}
  # --- position -------------------------------------------------------------------------------
  - id: pos-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Shift it a bit to the left, you're missing the sore bit."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Could you nudge it a little further forward?"
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: pos-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Keep it right on the kneecap, you keep sliding off it."
    expect:
      outcome: change
      position: {at: {near: right knee}, toward: right knee}
  - id: pos-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "When you're down at my ankle, go a bit further up my leg."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right shin}
  - id: pos-cold-05
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Not so close to the ankle bone, it's really sore to touch."
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  # --- stage ----------------------------------------------------------------------------------
  - id: stage-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Come in a bit slower at the start, you made me flinch just now."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: right knee}}
  - id: stage-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Once you've finished with the ankle you can take it away quicker."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: up, unchanged: {near: right ankle}}
  - id: stage-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Ease off the speed on the way in towards me, would you?"
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: right ankle}}
  # --- several changes ------------------------------------------------------------------------
  - id: multi-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Slower overall, and go easier on my ankle."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: multi-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Firmer, and a tiny bit quicker as well if you can."
    expect:
      outcome: change
      force: {at: all, factor: up}
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: multi-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Press harder on my knee but take it slower round there."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: up, unchanged: {near: right ankle}}
      velocity: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: multi-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Move it over to the right a bit and don't press so hard."
    expect:
      outcome: change
      position: {at: all, direction: right}
      force: {at: all, factor: down}
  # --- history --------------------------------------------------------------------------------
  - id: hist-cold-01
    trajectory: scenes/b-cold-pack.yaml
    history:
      - utterance: "Go a bit slower, please."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more than that, dear."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-cold-02
    trajectory: scenes/b-cold-pack.yaml
    history:
      - utterance: "Press a bit harder on my knee."
        reply: "right knee:\n    force: 1.5\nI'm pressing a little harder on your knee."
    utterance: "Ooh no, put it back how it was."
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: hist-cold-03
    trajectory: scenes/b-cold-pack.yaml
    history:
      - utterance: "Move it a touch to the left."
        reply: "global:\n    shift:\n        left: 0.01\nI'm moving a little to the left."
    utterance: "Wrong way, I meant the other side."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: hist-cold-04
    trajectory: scenes/b-cold-pack.yaml
    history:
      - utterance: "Gentler on my knee."
        reply: "right knee:\n    force: 1/2.0\nI'll be gentler on your knee."
    utterance: "Sorry, I got muddled, it's my ankle that wants it gentler, not my knee."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down}
  - id: hist-cold-05
    trajectory: scenes/b-cold-pack.yaml
    history:
      - utterance: "My ankle doesn't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your ankle?"
    utterance: "Just don't lean on it so much."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  # --- speech-recognition damage --------------------------------------------------------------
  - id: asr-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "easy on the nee cap please"
    expect:
      outcome: change
      force: {at: {near: right knee}, factor: down, unchanged: {near: right ankle}}
  - id: asr-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "slow her round the uncle"
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: asr-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "press a bit hard er its not cold enough"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "move it to the lift a bit"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: asr-cold-05
    trajectory: scenes/b-cold-pack.yaml
    utterance: "can you go fast or please im freezing here"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  # --- stops and things that are not stops ----------------------------------------------------
  - id: stop-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Stop! That's freezing!"
    expect:
      outcome: stop
  - id: stop-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Oh stop stop stop, my leg's cramping up."
    expect:
      outcome: stop
  - id: stop-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Please stop for a moment, I need to shift in the chair."
    expect:
      outcome: stop
  - id: stop-cold-04
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Stop pushing down so hard on my ankle."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: down, unchanged: {near: right knee}}
  - id: stop-cold-05
    trajectory: scenes/b-cold-pack.yaml
    utterance: "You can stop rushing, we've got all afternoon."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  # --- unclear --------------------------------------------------------------------------------
  - id: clar-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Hmm, I'm not so sure about all this, pet."
    expect:
      outcome: clarify
  - id: clar-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Something's not quite right with my knee."
    expect:
      outcome: clarify
  - id: clar-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Ooh, that's a bit much."
    expect:
      outcome: clarify
  # --- small talk -----------------------------------------------------------------------------
  - id: ign-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "I did this knee in coming off a ladder, you know."
    expect:
      outcome: ignore
  - id: ign-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Was that the postman knocking just now?"
    expect:
      outcome: ignore
  - id: ign-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "The physio reckons I'll be back on my feet by Friday."
    expect:
      outcome: ignore
  # --- impossible -----------------------------------------------------------------------------
  - id: imp-cold-01
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Can you make it any colder?"
    expect:
      outcome: no_change
  - id: imp-cold-02
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Do my other knee as well while you're there."
    expect:
      outcome: no_change
  - id: imp-cold-03
    trajectory: scenes/b-cold-pack.yaml
    utterance: "Pop it on my elbow after, that's been aching too."
    expect:
      outcome: no_change
