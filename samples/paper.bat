# The paper's training protocol as a batchman program: samples/paper.sh's
# training step (elman-train --learn-func JE_Rprop --learn-params 0.001 0.01 5 0
# --init-func JE_Weights --init-params 0.0001 -0.0001 0 1 0.2 --seed 1
# --cycles 1000 --test-interval 10 --keep best --save-every 100) for seed 1.
# Run it with snns-batch -f paper.bat (or SNNS's batchman) in a folder that
# holds paper.net, learn.pat and gen.pat as paper.sh makes them; it prints
# every tested cycle as "cycle training-SSE test-SSE test-MSE", keeps the net
# of the lowest test SSE in best.net and a checkpoint every 100 cycles.
loadNet("paper.net")
loadPattern("gen.pat")
loadPattern("learn.pat")
setLearnFunc("JE_Rprop", 0.001, 0.01, 5, 0)
setSeed(1)
setInitFunc("JE_Weights", 0.0001, -0.0001, 0, 1, 0.2)
initNet()
best := 1e30
best_cycle := 0
for c := 1 to 1000 do
  trainNet()
  if c mod 100 == 0 then
    saveNet("ckpt_" + c + ".net")
  endif
  if c mod 10 == 0 then
    train_sse := SSE
    setPattern("gen.pat")
    testNet()
    print(CYCLES, " ", train_sse, " ", SSE, " ", MSE)
    if SSE < best then
      best := SSE
      best_cycle := CYCLES
      saveNet("best.net")
    endif
    setPattern("learn.pat")
  endif
endfor
print("best test SSE ", best, " at cycle ", best_cycle)
