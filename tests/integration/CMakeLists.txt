# integration tests (several processes)
