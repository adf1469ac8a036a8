"""DEAP 1.3's GA loop on Rastrigin-10 with the settings of configs/rastrigin.json: population
100, SBX (probability 0.9, eta 15), polynomial mutation (eta 20, probability 1/dimension per
gene), tournament of 3, 2 elites. Prints one JSON object: generations, evaluations, seconds.

usage: deap_ga.py GENERATIONS SEED
"""
import json
import math
import random
import sys
import time

from deap import base, creator, tools

LOW, UP, DIM, POP, ELITES = -5.12, 5.12, 10, 100, 2


def rastrigin(x):
    return (10.0 * len(x) + sum(v * v - 10.0 * math.cos(2.0 * math.pi * v) for v in x),)


def main():
    generations, seed = int(sys.argv[1]), int(sys.argv[2])
    random.seed(seed)
    creator.create("FitnessMin", base.Fitness, weights=(-1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMin)
    tb = base.Toolbox()
    tb.register("individual", tools.initRepeat, creator.Individual,
                lambda: random.uniform(LOW, UP), DIM)
    tb.register("population", tools.initRepeat, list, tb.individual)
    tb.register("evaluate", rastrigin)
    tb.register("mate", tools.cxSimulatedBinaryBounded, eta=15.0, low=LOW, up=UP)
    tb.register("mutate", tools.mutPolynomialBounded, eta=20.0, low=LOW, up=UP, indpb=1.0 / DIM)
    tb.register("select", tools.selTournament, tournsize=3)

    start = time.perf_counter()
    evaluations = 0
    pop = tb.population(n=POP)
    for ind in pop:
        ind.fitness.values = tb.evaluate(ind)
    evaluations += len(pop)
    for _ in range(generations - 1):
        elites = [tb.clone(i) for i in tools.selBest(pop, ELITES)]
        offspring = [tb.clone(i) for i in tb.select(pop, POP - ELITES)]
        for a, b in zip(offspring[::2], offspring[1::2]):
            if random.random() < 0.9:
                tb.mate(a, b)
                del a.fitness.values, b.fitness.values
        for ind in offspring:
            tb.mutate(ind)
            del ind.fitness.values
        for ind in offspring:
            ind.fitness.values = tb.evaluate(ind)
        evaluations += len(offspring)
        pop = elites + offspring
    seconds = time.perf_counter() - start
    best = min(i.fitness.values[0] for i in pop)
    print(json.dumps({"generations": generations, "evaluations": evaluations,
                      "seconds": seconds, "best": best}))


if __name__ == "__main__":
    main()
