# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: vel-chk-cross-eyed-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Slow down a little, dear, it's making me go cross-eyed watching you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-chk-hairdresser-02
  trajectory: scenes/cheek-cream.yaml
  utterance: Come on, speed it up, I've got the hairdresser at eleven.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-chk-half-03
  trajectory: scenes/cheek-cream.yaml
  utterance: He'd like it at about half the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
- id: vel-chk-snails-pace-04
  trajectory: scenes/cheek-cream.yaml
  utterance: Dude, this is taking forever, go way faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-chk-eczema-left-05
  trajectory: scenes/cheek-cream.yaml
  utterance: Take your time over the left cheek, that's where the eczema is.
  expect:
    outcome: change
    velocity:
      at: {near: left cheek}
      factor: down
      unchanged: &id002 [1, 18]
- id: frc-chk-tissue-paper-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Lighter touch, please, my skin's like tissue paper these days.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-chk-sitting-on-top-02
  trajectory: scenes/cheek-cream.yaml
  utterance: You can rub it in a bit more firmly than that, it's just sitting on top.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-chk-nicked-chin-03
  trajectory: scenes/cheek-cream.yaml
  utterance: Go easy on my chin, I nicked it shaving.
  expect:
    outcome: change
    force:
      at: {near: chin}
      factor: down
- id: frc-chk-drinking-it-up-04
  trajectory: scenes/cheek-cream.yaml
  utterance: The right side could take a bit more pressure, it's drinking the cream up.
  expect:
    outcome: change
    force:
      at: {near: right cheek}
      factor: [1.05, 1.7]
- id: frc-chk-way-too-hard-05
  trajectory: scenes/cheek-cream.yaml
  utterance: Ow! That's way too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: pos-chk-left-eye-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Mind my left eye, I don't want that stuff in it.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      away_from: left eye
- id: pos-chk-higher-jaw-02
  trajectory: scenes/cheek-cream.yaml
  utterance: Go a touch higher on my cheeks, you're too near my jaw.
  expect:
    outcome: change
    position:
      at: &id003 [3, 4, 5, 6, 9, 10, 11, 12]
      direction: up
- id: pos-chk-smidge-left-03
  trajectory: scenes/cheek-cream.yaml
  utterance: You want to be over a smidge to my left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: pos-chk-right-ear-04
  trajectory: scenes/cheek-cream.yaml
  utterance: Go further out towards my right ear, it's dry all along there.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      toward: right ear
- id: pos-chk-under-lip-05
  trajectory: scenes/cheek-cream.yaml
  utterance: Go up a little from my chin, there's a dry patch just under my lip.
  expect:
    outcome: change
    position:
      at: {near: chin}
      toward: mouth
- id: pos-chk-tickles-06
  trajectory: scenes/cheek-cream.yaml
  utterance: Don't get so close to my nose, it tickles.
  expect:
    outcome: change
    position:
      at: {closest: nose, count: 4}
      away_from: nose
- id: stage-chk-unnerving-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Come at my face a bit slower, it's unnerving seeing it coming.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 9, 10, 11, 12, 15, 16]
- id: stage-chk-zip-away-02
  trajectory: scenes/cheek-cream.yaml
  utterance: When you've finished you can zip away quicker.
  expect:
    outcome: change
    velocity:
      at: [17, 18]
      factor: up
      unchanged: *id001
- id: stage-chk-crossing-over-03
  trajectory: scenes/cheek-cream.yaml
  utterance: Don't hang about crossing over from one cheek to the other.
  expect:
    outcome: change
    velocity:
      at: [7, 8]
      factor: up
      unchanged: [3, 4, 5, 10, 11, 12, 15, 16]
- id: multi-chk-ever-so-sensitive-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Slower, and a lot gentler, I'm ever so sensitive.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.33, 0.56]
- id: multi-chk-quicker-soft-chin-02
  trajectory: scenes/cheek-cream.yaml
  utterance: Quicker overall, but keep it soft round my chin.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: chin}
      factor: down
- id: multi-chk-higher-lighter-03
  trajectory: scenes/cheek-cream.yaml
  utterance: Bit higher and a bit lighter, please.
  expect:
    outcome: change
    position: {at: all, direction: up}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-chk-right-eye-slow-04
  trajectory: scenes/cheek-cream.yaml
  utterance: Keep away from my right eye and slow down round there.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right eye
    velocity:
      at: {near: right cheek}
      factor: down
      unchanged: *id002
- id: hist-chk-even-less-01
  trajectory: scenes/cheek-cream.yaml
  history:
  - {utterance: Use less pressure., reply: "global:\n    force: 1/2.0\nI'm using half the pressure."}
  utterance: Even less than that, honestly.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-chk-back-where-02
  trajectory: scenes/cheek-cream.yaml
  history:
  - {utterance: A bit more to the left., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a\
      \ little to your left."}
  utterance: Hmm, no, go back to where you were.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: hist-chk-too-rough-03
  trajectory: scenes/cheek-cream.yaml
  history:
  - {utterance: That's not very nice., reply: "global:\n    clarification: true\nWhat isn't nice about\
      \ it?"}
  utterance: It's just too rough, that's all.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-chk-other-cheek-04
  trajectory: scenes/cheek-cream.yaml
  history:
  - {utterance: Slow down on my left cheek., reply: "left cheek:\n    velocity: 1/2.0\nI'll go slower\
      \ on your left cheek."}
  utterance: No, my other cheek, the right one.
  expect:
    outcome: change
    velocity:
      at: {near: right cheek}
      factor: down
      unchanged: *id002
- id: hist-chk-smidge-more-05
  trajectory: scenes/cheek-cream.yaml
  history:
  - {utterance: Go a tiny bit further towards my ear., reply: "right ear:\n    attract: 1.3\nI'm moving\
      \ a little closer to your ear."}
  utterance: Ooh yes, a smidge more of that.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      toward: right ear
- id: asr-chk-gentle-her-01
  trajectory: scenes/cheek-cream.yaml
  utterance: be gentle her on my left cheek
  expect:
    outcome: change
    force:
      at: {near: left cheek}
      factor: down
- id: asr-chk-slowdown-02
  trajectory: scenes/cheek-cream.yaml
  utterance: slowdown a bit its to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-chk-right-i-03
  trajectory: scenes/cheek-cream.yaml
  utterance: keep it away from my right I
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right eye
- id: asr-chk-hire-04
  trajectory: scenes/cheek-cream.yaml
  utterance: go a bit hire your on my jaw
  expect:
    outcome: change
    position:
      at: *id003
      direction: up
- id: stop-chk-in-my-eye-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Stop! Stop! I've got cream in my eye!
  expect: {outcome: stop}
- id: stop-chk-sneeze-02
  trajectory: scenes/cheek-cream.yaml
  utterance: Could you stop for a moment, please? I need to sneeze.
  expect: {outcome: stop}
- id: stop-chk-enough-03
  trajectory: scenes/cheek-cream.yaml
  utterance: That's enough now. Stop.
  expect: {outcome: stop}
- id: stop-chk-rubbing-not-stop-04
  trajectory: scenes/cheek-cream.yaml
  utterance: Stop rubbing quite so hard on my chin.
  expect:
    outcome: change
    force:
      at: {near: chin}
      factor: down
- id: clar-chk-bit-funny-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Mm, that feels a bit funny.
  expect: {outcome: clarify}
- id: clar-chk-right-cheek-02
  trajectory: scenes/cheek-cream.yaml
  utterance: I don't like how that feels on my right cheek.
  expect: {outcome: clarify}
- id: clar-chk-not-really-03
  trajectory: scenes/cheek-cream.yaml
  utterance: Er... no, not really like that, love.
  expect: {outcome: clarify}
- id: ign-chk-cucumber-01
  trajectory: scenes/cheek-cream.yaml
  utterance: This cream smells lovely, is it the cucumber one?
  expect: {outcome: no_change}
- id: ign-chk-ponds-02
  trajectory: scenes/cheek-cream.yaml
  utterance: I used Pond's cold cream every night for forty years, you know.
  expect: {outcome: ignore}
- id: ign-chk-glasses-03
  trajectory: scenes/cheek-cream.yaml
  utterance: Jean, can you pass me my glasses when it's finished?
  expect: {outcome: ignore}
- id: imp-chk-neck-01
  trajectory: scenes/cheek-cream.yaml
  utterance: Do my neck as well while you're at it.
  expect: {outcome: no_change}
- id: imp-chk-freezing-02
  trajectory: scenes/cheek-cream.yaml
  utterance: Any chance of warming that cream up? It's like ice on my face.
  expect: {outcome: no_change}
