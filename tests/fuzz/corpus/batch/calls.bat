print(SSE, MSE, SSEPU, CYCLES, PAT, EXIT_CODE, SIGNAL)
trainNet()
loadNet("x.net")
setLearnFunc("Rprop", 0.1, 50, 4)
