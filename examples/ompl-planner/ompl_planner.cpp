// ompl-planner: OMPL's geometric planners as curvature-bench contestants, over the external
// planner protocol (docs/external-planners.md): one JSON request per line on stdin, one JSON
// reply per line on stdout.
//
// A request's params.planner names the planner (RRT, RRTConnect, RRTstar, InformedRRTstar,
// BITstar, ABITstar, AITstar, FMT, PRM, PRMstar, LazyPRMstar, KPIECE1, EST, SBL); every other
// param but `resolution` goes to the planner's ParamSet by name, and a name it does not know
// fails the trial naming it. The state space is R^2, or OMPL's Dubins space when the problem
// gives a turning radius; our obstacles (closed sets) are its state validity checker, and
// OMPL's discrete motion validator checks motions at `resolution` (a share of the space's
// extent, OMPL's own default 0.01). The path is judged by curvature-bench's judge, exactly.
//
// Design choices:
// - Each trial runs in a child process forked for it: OMPL seeds its generators once per
//   process, so a fresh child seeded from the request's seed makes every trial reproducible
//   whatever trials the process served before; and an OMPL abort (its Dubins space asserts in
//   some runs) fails that trial only, which the parent answers for.
// - The reply's cpu_us is the child's CPU time in solve() alone; progress holds every
//   improvement OMPL reports through its intermediate-solution callback.
// - Budgets: time_ms and collision_checks (each state validity test one check) end solve();
//   OMPL keeps no count of iterations or samples, so those are not honoured.

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <ctime>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using json = nlohmann::json;

namespace {

// A trial's failure, with the reason its reply gives.
struct Failed {
    std::string why;
};

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// One obstacle of the request, as a closed set.
struct Obstacle {
    std::string type;
    double cx = 0, cy = 0, r = 0;                    // circle
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;           // rect
    std::vector<std::pair<double, double>> points;   // polygon
    double ox = 0, oy = 0, cell = 1;                 // grid
    std::vector<std::string> rows;

    bool contains(double x, double y) const {
        if (type == "circle") return std::hypot(x - cx, y - cy) <= r;
        if (type == "rect") return x0 <= x && x <= x1 && y0 <= y && y <= y1;
        if (type == "polygon") return in_polygon(x, y);
        return in_grid(x, y);
    }

    bool in_polygon(double x, double y) const {
        bool inside = false;
        for (size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
            auto [xi, yi] = points[i];
            auto [xj, yj] = points[j];
            // On an edge counts as inside: the sets are closed.
            double cross = (xj - xi) * (y - yi) - (yj - yi) * (x - xi);
            bool within = std::min(xi, xj) <= x && x <= std::max(xi, xj) &&
                          std::min(yi, yj) <= y && y <= std::max(yi, yj);
            if (std::abs(cross) <= 1e-12 && within) return true;
            if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi)
                inside = !inside;
        }
        return inside;
    }

    // A closed blocked cell holds its boundary, so a point on a cell edge is tested against
    // every cell it touches.
    bool in_grid(double x, double y) const {
        double u = (x - ox) / cell, v = (y - oy) / cell;
        long height = long(rows.size());
        for (long row : {long(std::floor(v)), long(std::ceil(v)) - 1}) {
            for (long col : {long(std::floor(u)), long(std::ceil(u)) - 1}) {
                if (row < 0 || row >= height || col < 0) continue;
                const std::string &line = rows[size_t(row)];
                if (col < long(line.size()) && line[size_t(col)] == '@') return true;
            }
        }
        return false;
    }
};

Obstacle obstacle_of(const json &o) {
    Obstacle ob;
    ob.type = o.at("type").get<std::string>();
    if (ob.type == "circle") {
        ob.cx = o.at("center").at(0), ob.cy = o.at("center").at(1), ob.r = o.at("radius");
    } else if (ob.type == "rect") {
        ob.x0 = o.at("min").at(0), ob.y0 = o.at("min").at(1);
        ob.x1 = o.at("max").at(0), ob.y1 = o.at("max").at(1);
    } else if (ob.type == "polygon") {
        for (const auto &p : o.at("points")) ob.points.emplace_back(p.at(0), p.at(1));
    } else if (ob.type == "grid") {
        ob.ox = o.at("origin").at(0), ob.oy = o.at("origin").at(1), ob.cell = o.at("cell");
        for (const auto &row : o.at("rows")) ob.rows.push_back(row.get<std::string>());
    } else {
        throw Failed{"unknown obstacle type " + ob.type};
    }
    return ob;
}

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;

template <class P>
Factory make() {
    return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
}

const std::map<std::string, Factory> &planners() {
    static const std::map<std::string, Factory> all = {
        {"RRT", make<og::RRT>()},
        {"RRTConnect", make<og::RRTConnect>()},
        {"RRTstar", make<og::RRTstar>()},
        {"InformedRRTstar", make<og::InformedRRTstar>()},
        {"BITstar", make<og::BITstar>()},
        {"ABITstar", make<og::ABITstar>()},
        {"AITstar", make<og::AITstar>()},
        {"FMT", make<og::FMT>()},
        {"PRM", make<og::PRM>()},
        {"PRMstar", make<og::PRMstar>()},
        {"LazyPRMstar", make<og::LazyPRMstar>()},
        {"KPIECE1", make<og::KPIECE1>()},
        {"EST", make<og::EST>()},
        {"SBL", make<og::SBL>()},
    };
    return all;
}

std::string param_text(const json &v) {
    if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
    if (v.is_string()) return v.get<std::string>();
    std::ostringstream s;
    s.precision(17);
    s << v.get<double>();
    return s.str();
}

// The reply to one request, in this (child) process.
json plan(const json &request) {
    const json &problem = request.at("problem");
    const json &params = request.value("params", json::object());
    if (!params.contains("planner")) throw Failed{"params.planner names no OMPL planner"};
    std::string name = params.at("planner").get<std::string>();
    auto factory = planners().find(name);
    if (factory == planners().end()) throw Failed{"unknown OMPL planner " + name};

    std::vector<Obstacle> obstacles;
    for (const auto &o : problem.at("obstacles")) obstacles.push_back(obstacle_of(o));
    const json &lo = problem.at("bounds").at("min"), &hi = problem.at("bounds").at("max");
    bool dubins = !problem.at("turning_radius").is_null();
    ob::StateSpacePtr space;
    if (dubins) {
        space = std::make_shared<ob::DubinsStateSpace>(problem.at("turning_radius").get<double>());
    } else {
        space = std::make_shared<ob::RealVectorStateSpace>(2);
    }
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, lo.at(0)), bounds.setLow(1, lo.at(1));
    bounds.setHigh(0, hi.at(0)), bounds.setHigh(1, hi.at(1));
    if (dubins) {
        space->as<ob::SE2StateSpace>()->setBounds(bounds);
    } else {
        space->as<ob::RealVectorStateSpace>()->setBounds(bounds);
    }

    auto si = std::make_shared<ob::SpaceInformation>(space);
    std::atomic<unsigned long> checks{0};
    auto xy = [dubins](const ob::State *s) {
        if (dubins) {
            auto *se2 = s->as<ob::SE2StateSpace::StateType>();
            return std::make_pair(se2->getX(), se2->getY());
        }
        auto *rv = s->as<ob::RealVectorStateSpace::StateType>();
        return std::make_pair(rv->values[0], rv->values[1]);
    };
    si->setStateValidityChecker([&](const ob::State *s) {
        ++checks;
        if (!si->satisfiesBounds(s)) return false;
        auto [x, y] = xy(s);
        for (const auto &o : obstacles)
            if (o.contains(x, y)) return false;
        return true;
    });
    si->setStateValidityCheckingResolution(params.value("resolution", 0.01));
    si->setup();

    auto state = [&](const json &p) {
        ob::ScopedState<> s(space);
        s[0] = p.at(0).get<double>(), s[1] = p.at(1).get<double>();
        if (dubins) s[2] = p.size() > 2 ? p.at(2).get<double>() : 0.0;
        return s;
    };
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(state(problem.at("start")), state(problem.at("goal")),
                                problem.at("goal_tolerance").get<double>());
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    // Never satisfied: an anytime planner improves until a limit ends it, as ours do.
    objective->setCostThreshold(ob::Cost(0.0));
    pdef->setOptimizationObjective(objective);

    double started = 0;
    json progress = json::array();
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost) {
            double c = cost.value();
            if (!progress.empty() && c >= progress.back().at("cost").get<double>()) return;
            progress.push_back({{"elapsed_us", (cpu_seconds() - started) * 1e6},
                                {"cost", c},
                                {"collision_checks", checks.load()}});
        });

    ob::PlannerPtr planner = (factory->second)(si);
    for (const auto &[key, value] : params.items()) {
        if (key == "planner" || key == "resolution") continue;
        if (!planner->params().setParam(key, param_text(value)))
            throw Failed{"OMPL's " + name + " has no parameter " + key + " taking " +
                         param_text(value)};
    }
    planner->setProblemDefinition(pdef);
    planner->setup();

    const json budget = request.value("budget", json::object());
    double limit_s = request.at("time_limit_ms").get<double>() / 1000.0;
    if (budget.contains("time_ms")) limit_s = std::min(limit_s, budget.at("time_ms").get<double>() / 1000.0);
    unsigned long check_cap = budget.value("collision_checks", 0ul);
    bool out_of_checks = false;
    auto ptc = ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(limit_s),
        ob::PlannerTerminationCondition([&] {
            out_of_checks = check_cap > 0 && checks.load() >= check_cap;
            return out_of_checks;
        }));
    started = cpu_seconds();
    ob::PlannerStatus status = planner->solve(ptc);
    double cpu_us = (cpu_seconds() - started) * 1e6;

    ob::PlannerData data(si);
    planner->getPlannerData(data);
    json reply = {{"cpu_us", cpu_us},
                  {"vertices", data.numVertices()},
                  {"edges", data.numEdges()},
                  {"collision_checks", checks.load()}};
    if (out_of_checks) reply["stopped_by"] = "collision_checks";
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        reply["status"] = "failed";
        reply["failure"] = out_of_checks ? "budget" : status.asString();
        return reply;
    }
    auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
    json points = json::array();
    for (const ob::State *s : path->getStates()) {
        auto [x, y] = xy(s);
        if (dubins) {
            points.push_back({x, y, s->as<ob::SE2StateSpace::StateType>()->getYaw()});
        } else {
            points.push_back({x, y});
        }
    }
    reply["status"] = "solved";
    reply["path"] = points;
    if (!progress.empty()) reply["progress"] = progress;
    return reply;
}

// Runs one request in a forked child and returns the reply line it wrote, or a failed reply
// saying how the child ended without one.
std::string serve(const std::string &line) {
    int fds[2];
    if (pipe(fds) != 0) return R"({"status":"failed","failure":"ompl-planner: no pipe"})";
    pid_t child = fork();
    if (child == 0) {
        close(fds[0]);
        std::string out;
        try {
            json request = json::parse(line);
            ompl::RNG::setSeed(request.at("seed").get<std::uint64_t>() % 4294967295u + 1);
            out = plan(request).dump();
        } catch (const Failed &f) {
            out = json{{"status", "failed"}, {"failure", f.why}}.dump();
        } catch (const std::exception &e) {
            out = json{{"status", "failed"}, {"failure", std::string("bad request: ") + e.what()}}
                      .dump();
        }
        out += '\n';
        size_t written = 0;
        while (written < out.size()) {
            ssize_t n = write(fds[1], out.data() + written, out.size() - written);
            if (n <= 0) break;
            written += size_t(n);
        }
        _exit(0);
    }
    close(fds[1]);
    std::string reply;
    char buffer[65536];
    ssize_t n;
    while ((n = read(fds[0], buffer, sizeof buffer)) > 0) reply.append(buffer, size_t(n));
    close(fds[0]);
    int how = 0;
    waitpid(child, &how, 0);
    if (!reply.empty() && reply.back() == '\n') {
        reply.pop_back();
        return reply;
    }
    std::string why = WIFSIGNALED(how) ? "OMPL ended on signal " + std::to_string(WTERMSIG(how))
                                       : "OMPL ended without a reply";
    return json{{"status", "failed"}, {"failure", why}}.dump();
}

}  // namespace

int main() {
    // OMPL's own messages go to stderr, which the harness keeps in its log.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::string line;
    while (std::getline(std::cin, line)) {
        if (line.empty()) continue;
        std::cout << serve(line) << '\n' << std::flush;
    }
    return 0;
}
