# expect: tests/gaits/bad/empty.yaml:1:1: error: the gait file is empty
