# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
- id: vel-ft-tickles-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Slow down a little, it tickles when it's quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-ft-moveon-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Crikey, this is taking forever. Can you get a move on?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-ft-twice-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Do it twice as quick as that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-ft-rightankle-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: Take your time over my right ankle, I like that bit.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: left ankle}
- id: vel-ft-goodfoot-05
  trajectory: scenes/foot-top-cream.yaml
  utterance: You can go loads quicker on the left foot, it's the good one.
  expect:
    outcome: change
    velocity:
      at: {near: left toes}
      factor: up
      unchanged: {near: right toes}
- id: frc-ft-heavyhanded-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Bit heavy-handed there, lighten up, will you.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-ft-rubitin-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Rub it in properly, you're barely touching me.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-ft-sensitive-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Softer on my toes, they're ever so sensitive.
  expect:
    outcome: change
    force:
      at: {near: left toes}
      factor: down
      unchanged: {near: left ankle}
- id: frc-ft-flaky-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: Rub a bit firmer over my left ankle, the skin's all flaky there.
  expect:
    outcome: change
    force:
      at: {near: left ankle}
      factor: up
      unchanged: {near: left toes}
- id: frc-ft-third-05
  trajectory: scenes/foot-top-cream.yaml
  utterance: Try about a third less pressure on my feet.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: pos-ft-keepclear-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Keep clear of my right ankle, please.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: pos-ft-endtoes-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: On my right foot, go right to the end of the toes, you're missing them.
  expect:
    outcome: change
    position:
      at: {near: right toes}
      toward: right toes
- id: pos-ft-pastankle-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Can you go a bit further up my leg, past the ankle?
  expect:
    outcome: change
    position:
      at: {near: left ankle}
      toward: left knee
- id: pos-ft-ontotoes-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: Bring it further down, more onto the toes.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right toes
- id: pos-ft-ingrown-05
  trajectory: scenes/foot-top-cream.yaml
  utterance: Keep off the left toes, I've an ingrown nail.
  expect:
    outcome: change
    position:
      at: {near: left toes}
      away_from: left toes
- id: pos-ft-dryskin-06
  trajectory: scenes/foot-top-cream.yaml
  utterance: Get in closer to my ankles, there's all dry skin round them.
  expect:
    outcome: change
    position:
      at: {near: left ankle}
      toward: left ankle
- id: stage-ft-comingat-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: When you're coming at me, do it slower, it's a bit unnerving.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-ft-hangabout-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Once you've finished, no need to hang about, head off quicker.
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-ft-air-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: When it's just moving through the air it can go quicker. Keep the rubbing the same speed.
  expect:
    outcome: change
    velocity:
      at: [1, 2, 5, 6, 9, 10, 13, 14, 17, 18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: multi-ft-ticklish-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Gentler and slower, I'm ticklish.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-ft-twofeet-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Faster on the left foot, and lighter on the right one.
  expect:
    outcome: change
    velocity:
      at: {near: left toes}
      factor: up
      unchanged: {near: right toes}
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: left ankle}
- id: multi-ft-slowcloser-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Bit slower, and come closer to my ankles.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: right ankle}
      toward: right ankle
- id: multi-ft-rightankle-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: Slow down over my right ankle and press a little more there.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: left ankle}
    force:
      at: {near: right ankle}
      factor: up
      unchanged: {near: left ankle}
- id: hist-ft-evensofter-01
  trajectory: scenes/foot-top-cream.yaml
  history:
  - {utterance: 'Gentler, please.', reply: "global:\n    force: 1/2.0\nI'm being gentler."}
  utterance: Even softer than that.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-ft-putback-02
  trajectory: scenes/foot-top-cream.yaml
  history:
  - {utterance: Go quicker., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Actually, put it back the way it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: hist-ft-bitfast-03
  trajectory: scenes/foot-top-cream.yaml
  history:
  - {utterance: I don't know about this., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: It's just going a bit fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: hist-ft-rightone-04
  trajectory: scenes/foot-top-cream.yaml
  history:
  - {utterance: Softer around the ankle., reply: "left ankle:\n    force: 1/2.0\nI'll be gentler at your\
      \ left ankle."}
  utterance: No, my right ankle, the left one's fine.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
- id: hist-ft-littlemore-05
  trajectory: scenes/foot-top-cream.yaml
  history:
  - {utterance: Come in closer to my toes., reply: "left toes:\n    attract: 2.0\nright toes:\n    attract:\
      \ 2.0\nI'm moving closer to your toes."}
  utterance: Little bit more, yeah.
  expect:
    outcome: change
    position:
      at: {near: left toes}
      toward: left toes
- id: asr-ft-uncle-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: softer round my left uncle
  expect:
    outcome: change
    force:
      at: {near: left ankle}
      factor: down
      unchanged: {near: left toes}
- id: asr-ft-solower-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: go so lower please
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-ft-tows-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: lighter on my right tows please
  expect:
    outcome: change
    force:
      at: {near: right toes}
      factor: down
      unchanged: {near: right ankle}
- id: asr-ft-fasther-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: move a touch quick her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: stop-ft-enough-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Stop, I think my feet have had enough now.
  expect: {outcome: stop}
- id: stop-ft-badtoe-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Oh stop, stop, you've knocked my bad toe.
  expect: {outcome: stop}
- id: stop-ft-loo-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Please stop for a minute, I need the loo.
  expect: {outcome: stop}
- id: stop-ft-dontstop-04
  trajectory: scenes/foot-top-cream.yaml
  utterance: Don't stop, that's lovely and soothing.
  expect: {outcome: ignore}
- id: clar-ft-rightfoot-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: That doesn't feel quite right on my right foot.
  expect: {outcome: clarify}
- id: clar-ft-differently-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Erm... can you do it differently?
  expect: {outcome: clarify}
- id: clar-ft-weird-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: It's weird, I can't describe it.
  expect: {outcome: clarify}
- id: ign-ft-coconut-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Ooh, this cream smells like coconut, doesn't it?
  expect: {outcome: no_change}
- id: ign-ft-mum-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: My feet have always been ugly, my mum's were just the same.
  expect: {outcome: ignore}
- id: ign-ft-birds-03
  trajectory: scenes/foot-top-cream.yaml
  utterance: Can you hear the birds outside? Lovely, isn't it.
  expect: {outcome: no_change}
- id: imp-ft-varnish-01
  trajectory: scenes/foot-top-cream.yaml
  utterance: Could you paint my toenails after? Something pink.
  expect: {outcome: no_change}
- id: imp-ft-warmcream-02
  trajectory: scenes/foot-top-cream.yaml
  utterance: Can you warm the cream up first? It's cold.
  expect: {outcome: no_change}
