# cases/heldout25: held-back set, never tune on it (see README.md)
cases:
  - id: obj-fil-vel-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Ooh, that's a bit quick. Ease off the speed a touch, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-fil-vel-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Go slowly past the desk fan, it's a bit wobbly on its stand."
    expect:
      outcome: change
      velocity: {at: {near: desk fan}, factor: down, unchanged: {near: letter tray}}
  - id: obj-fil-vel-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Could you do it about a third faster than you are now?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.28, 1.39]}
  - id: obj-fil-frc-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Put some elbow grease into it, there are coffee rings all over the top."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-fil-frc-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Much lighter, you're making the whole cabinet rattle."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-fil-frc-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Not so heavy-handed near the pen pot, it'll tip over."
    expect:
      outcome: change
      force: {at: {near: pen pot}, factor: down, unchanged: {near: letter tray}}
  - id: obj-fil-frc-04
    trajectory: scenes/filing-cabinet.yaml
    utterance: "There's a sticky patch where the spider plant drips, can you press harder round there?"
    expect:
      outcome: change
      force: {at: {near: spider plant}, factor: up, unchanged: {near: desk fan}}
  - id: obj-fil-pos-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Get right in around the pen pot, that's where all the pencil shavings end up."
    expect:
      outcome: change
      position: {at: {near: pen pot}, toward: pen pot}
  - id: obj-fil-pos-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Could you keep a bit further from the desk fan? I don't want the cable pulled out."
    expect:
      outcome: change
      position: {at: {near: desk fan}, away_from: desk fan}
  - id: obj-fil-pos-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Shift over to the left a little, you keep missing that strip."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: left}
  - id: obj-fil-pos-04
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Move the whole thing a couple of centimetres to the right."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: right}
  - id: obj-fil-pos-05
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Reach a bit further forward, the back edge by the wall isn't getting done."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23], direction: forward}
  - id: obj-fil-stage-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "You can come over a bit quicker to start with, it takes ages before you even touch the top."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-fil-stage-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "When you've finished and you're heading back, slow right down, I'm usually sat just there."
    expect:
      outcome: change
      velocity: {at: [24, 25], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-fil-stage-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Don't hang about on your way back to your spot afterwards."
    expect:
      outcome: change
      velocity: {at: [24, 25], factor: up, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}
  - id: obj-fil-multi-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Slower and a lot gentler please, I've only just had it polished."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-fil-multi-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Speed up overall, but go softly by the pen pot."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: pen pot}, factor: down, unchanged: {near: letter tray}}
  - id: obj-fil-multi-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Stay clear of the desk fan and put more pressure on everywhere."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: desk fan}, away_from: desk fan}
  - id: obj-fil-hist-01
    trajectory: scenes/filing-cabinet.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Could you knock a little more off that?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-fil-hist-02
    trajectory: scenes/filing-cabinet.yaml
    history:
      - utterance: "Press harder near the letter tray."
        reply: "letter tray:\n    force: 2.0\nI'll press harder by the letter tray."
    utterance: "Oh, scrap that, I preferred it the way you had it."
    expect:
      outcome: change
      force: {at: {near: letter tray}, factor: down, unchanged: {near: desk fan}}
  - id: obj-fil-hist-03
    trajectory: scenes/filing-cabinet.yaml
    history:
      - utterance: "Get closer to the pen pot."
        reply: "pen pot:\n    attract: 2.0\nI'm moving closer to the pen pot."
    utterance: "No, sorry, I meant the spider plant."
    expect:
      outcome: change
      position: {at: {closest: spider plant, count: 2}, toward: spider plant}
  - id: obj-fil-hist-04
    trajectory: scenes/filing-cabinet.yaml
    history:
      - utterance: "Hmm, I'm not sure about that bit by the fan."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the desk fan?"
    utterance: "Just slow down there, it rocks about."
    expect:
      outcome: change
      velocity: {at: {near: desk fan}, factor: down, unchanged: {near: letter tray}}
  - id: obj-fil-asr-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "go slow are by the desk van please"
    expect:
      outcome: change
      velocity: {at: {near: desk fan}, factor: down, unchanged: {near: letter tray}}
  - id: obj-fil-asr-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "press hard or round the let a tray"
    expect:
      outcome: change
      force: {at: {near: letter tray}, factor: up, unchanged: {near: desk fan}}
  - id: obj-fil-asr-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "keep off the spider plan it's shedding leaves everywhere"
    expect:
      outcome: change
      position: {at: {near: spider plant}, away_from: spider plant}
  - id: obj-fil-asr-04
    trajectory: scenes/filing-cabinet.yaml
    utterance: "a bit gentle her all over"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-fil-stop-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Stop a minute, the phone's ringing."
    expect:
      outcome: stop
  - id: obj-fil-stop-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Oh stop, stop, you've caught the fan!"
    expect:
      outcome: stop
  - id: obj-fil-stop-03
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Don't stop on my account, you're nearly at the end of the last row."
    expect:
      outcome: no_change
  - id: obj-fil-stop-04
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Stop dawdling round the spider plant, it's only a bit of soil."
    expect:
      outcome: change
      velocity: {at: {near: spider plant}, factor: up, unchanged: {near: desk fan}}
  - id: obj-fil-clar-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Hmm, I'm not sure I like the way you're doing that."
    expect:
      outcome: clarify
  - id: obj-fil-clar-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "That's not right near the letter tray."
    expect:
      outcome: clarify
  - id: obj-fil-ign-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "It's freezing in this office today, isn't it?"
    expect:
      outcome: ignore
  - id: obj-fil-ign-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "I really must sort through all that paperwork one of these days."
    expect:
      outcome: ignore
  - id: obj-fil-imp-01
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Turn the fan up for me, it's stuffy in here."
    expect:
      outcome: no_change
  - id: obj-fil-imp-02
    trajectory: scenes/filing-cabinet.yaml
    utterance: "Go closer to the stapler, there's dust underneath it."
    expect:
      outcome: no_change
