# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
  - id: obj-lib-vel-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Could you slow it right down? We've got people reading."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: obj-lib-vel-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Go a tad quicker if you can, doors open at nine."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-lib-vel-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Take the bit round the globe more slowly, it spins if you catch it."
    expect:
      outcome: change
      velocity: {at: {near: globe}, factor: down, unchanged: {near: returns basket}}
  - id: obj-lib-vel-04
    trajectory: scenes/library-reading-table.yaml
    utterance: "You can whizz past the pencils a bit faster, they're not going anywhere."
    expect:
      outcome: change
      velocity: {at: {near: pencil pot}, factor: up, unchanged: {near: reading lamp}}
  - id: obj-lib-frc-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "You're bearing down too hard, that's an old oak table."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-lib-frc-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Firmer by the magnifier, somebody's left a sticky ring there."
    expect:
      outcome: change
      force: {at: {near: magnifying glass}, factor: up, unchanged: {near: globe}}
  - id: obj-lib-frc-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Softly round the reading lamp, please, the flex is a bit dodgy."
    expect:
      outcome: change
      force: {at: {near: reading lamp}, factor: down, unchanged: {near: pencil pot}}
  - id: obj-lib-pos-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Get right in close to the book stand, the dust collects underneath it."
    expect:
      outcome: change
      position: {at: {near: book stand}, toward: book stand}
  - id: obj-lib-pos-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Could you wipe nearer the returns box? That's where the coffee cups end up."
    expect:
      outcome: change
      position: {at: {near: returns basket}, toward: returns basket}
  - id: obj-lib-pos-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Don't get too near the lamps, the bulbs are hot."
    expect:
      outcome: change
      position: {at: {near: reading lamp}, away_from: reading lamp}
  - id: obj-lib-pos-04
    trajectory: scenes/library-reading-table.yaml
    utterance: "Reach a bit further across the table, you're missing the far edge."
    expect:
      outcome: change
      position: {at: [7, 10, 16], direction: forward}
  - id: obj-lib-pos-05
    trajectory: scenes/library-reading-table.yaml
    utterance: "Shift it a smidge to the right."
    expect:
      outcome: change
      position: {at: [7, 10, 16], direction: right}
  - id: obj-lib-pos-06
    trajectory: scenes/library-reading-table.yaml
    utterance: "Pull back towards me a couple of centimetres, you're too far over."
    expect:
      outcome: change
      position: {at: [7, 10, 16], direction: back}
  - id: obj-lib-stage-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Come across a bit slower at the start, before you begin wiping."
    expect:
      outcome: change
      velocity: {at: [2, 3], factor: down, unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
  - id: obj-lib-stage-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "When you've done the table, head back to the corner twice as fast."
    expect:
      outcome: change
      velocity: {at: [20, 21], factor: [1.8, 2.2], unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]}
  - id: obj-lib-multi-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Slow down, and press a little harder while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-lib-multi-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Gentler and slower near the magnifying glass, the lens is loose."
    expect:
      outcome: change
      velocity: {at: {near: magnifying glass}, factor: down, unchanged: {near: globe}}
      force: {at: {near: magnifying glass}, factor: down, unchanged: {near: globe}}
  - id: obj-lib-multi-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Keep clear of the pencil pot and go a touch quicker, we're running late."
    expect:
      outcome: change
      velocity: {at: {near: reading lamp}, factor: [1.05, 1.6]}
      position: {at: {near: pencil pot}, away_from: pencil pot}
  - id: obj-lib-hist-01
    trajectory: scenes/library-reading-table.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Bit less than that, it's only a coat of polish."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: obj-lib-hist-02
    trajectory: scenes/library-reading-table.yaml
    history:
      - utterance: "A little to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Whoops, I meant the other way."
    expect:
      outcome: change
      position: {at: [7, 10, 16], direction: right}
  - id: obj-lib-hist-03
    trajectory: scenes/library-reading-table.yaml
    history:
      - utterance: "Slow down by the globe."
        reply: "globe:\n    velocity: 1/2.0\nI'm slowing down by the globe."
    utterance: "Even slower than that, it's wobbling on its stand."
    expect:
      outcome: change
      velocity: {at: {near: globe}, factor: down, unchanged: {near: returns basket}}
  - id: obj-lib-hist-04
    trajectory: scenes/library-reading-table.yaml
    history:
      - utterance: "Hmm, the pencil pot."
        reply: "global:\n    clarification: true\nWhat would you like me to change around the pencil pot?"
    utterance: "Keep further off it, it tips over if you so much as look at it."
    expect:
      outcome: change
      position: {at: {near: pencil pot}, away_from: pencil pot}
  - id: obj-lib-asr-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "go slow are near the globe"
    expect:
      outcome: change
      velocity: {at: {near: globe}, factor: down, unchanged: {near: magnifying glass}}
  - id: obj-lib-asr-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "keep a way from the read in lamp"
    expect:
      outcome: change
      position: {at: {near: reading lamp}, away_from: reading lamp}
  - id: obj-lib-asr-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "be gentler by the magnifying class"
    expect:
      outcome: change
      force: {at: {near: magnifying glass}, factor: down, unchanged: {near: globe}}
  - id: obj-lib-asr-04
    trajectory: scenes/library-reading-table.yaml
    utterance: "a bit gentle or by the book stand"
    expect:
      outcome: change
      force: {at: {near: book stand}, factor: down, unchanged: {near: pencil pot}}
  - id: obj-lib-stop-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Stop! There's somebody's laptop charger on the table."
    expect:
      outcome: stop
  - id: obj-lib-stop-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Okay, please stop for now, the readers are coming in."
    expect:
      outcome: stop
  - id: obj-lib-stop-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Can you stop leaning on the table quite so heavily?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-lib-clar-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Hmm, that's not quite it, is it."
    expect:
      outcome: clarify
  - id: obj-lib-clar-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "I don't like what you're doing over by the globe."
    expect:
      outcome: clarify
  - id: obj-lib-clar-03
    trajectory: scenes/library-reading-table.yaml
    utterance: "Oh dear, no, not like that round the book stand."
    expect:
      outcome: clarify
  - id: obj-lib-ign-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "We've got the book club coming in at six tonight."
    expect:
      outcome: ignore
  - id: obj-lib-ign-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Did Maureen ever ring back about those overdue DVDs?"
    expect:
      outcome: ignore
  - id: obj-lib-imp-01
    trajectory: scenes/library-reading-table.yaml
    utterance: "Could you dust the tops of the shelves behind you while you're at it?"
    expect:
      outcome: no_change
  - id: obj-lib-imp-02
    trajectory: scenes/library-reading-table.yaml
    utterance: "Give the computer keyboard a wipe round too, it's filthy."
    expect:
      outcome: no_change
