SSE := 1
