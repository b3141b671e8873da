// A small command-line harness over libPRADA 1.2 (shoefer/mbrrl2), written for this project's
// benchmarks: it plans (PRADA, A-PRADA, UCT, SST) or learns rules from libPRADA's own files with
// the settings of libPRADA's demos, and prints one machine-readable line per call:
//
//   @peer<TAB>setup<TAB>key=value<TAB>...      grounding and setting up the planner
//   @peer<TAB>plan<TAB>key=value<TAB>...       one planning call
//   @peer<TAB>learn<TAB>key=value<TAB>...      one learning run
//
// Fields are separated by tabs; a plan is its actions separated by spaces, each written
// name(arg,arg) with libPRADA's object numbers. Everything libPRADA prints itself goes to the
// same streams (its progress dots without a newline), so each result line is preceded by a
// newline; only lines starting with "@peer" are meant for a program.
//
//   libprada_harness plan --symbols S --rules R --state ST --reward RW [--planner prada]
//       [--horizon 4] [--samples 500] [--softener 0.2] [--discount 0.95] [--episodes 2000]
//       [--uct-c 1] [--branch 3] [--noise-scaling 0.75] [--seed 1234] [--calls 1]
//       [--do-nothing 1]
//   libprada_harness learn --symbols S --data D --out RULES [--form sasas|sas_sas]
//       [--alpha 0.5] [--pmin 1e-10] [--pmin-default 1e-11] [--seed 12345]
//
// Built by `python -m benchmarks.peers build` against the library it builds.

#define MT_IMPLEMENT_TEMPLATES

#include <relational/prada.h>
#include <relational/learn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <time.h>

namespace {

typedef std::map<std::string, std::string> Options;

void usage_error(const std::string& message) {
  std::fprintf(stderr, "libprada_harness: %s\n", message.c_str());
  std::exit(2);
}

double now() {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

Options parse_options(int argc, char** argv, int first, const char* const* known) {
  Options options;
  for (int i = first; i < argc; i += 2) {
    std::string key(argv[i]);
    if (key.size() < 3 || key.compare(0, 2, "--") != 0)
      usage_error("expected an option --name, got '" + key + "'");
    key = key.substr(2);
    bool ok = false;
    for (const char* const* k = known; *k != NULL; ++k)
      if (key == *k) ok = true;
    if (!ok) usage_error("unknown option --" + key);
    if (i + 1 >= argc) usage_error("option --" + key + " needs a value");
    options[key] = argv[i + 1];
  }
  return options;
}

std::string text(const Options& o, const std::string& key, const char* fallback) {
  Options::const_iterator it = o.find(key);
  if (it != o.end()) return it->second;
  if (fallback == NULL) usage_error("option --" + key + " is required");
  return fallback;
}

double number(const Options& o, const std::string& key, const char* fallback) {
  std::string value = text(o, key, fallback);
  char* end = NULL;
  double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0')
    usage_error("option --" + key + " takes a number, got '" + value + "'");
  return x;
}

unsigned count(const Options& o, const std::string& key, const char* fallback) {
  double x = number(o, key, fallback);
  if (x < 0 || x != std::floor(x) || x > 4e9)
    usage_error("option --" + key + " takes a whole number >= 0, got '" + text(o, key, fallback)
                + "'");
  return (unsigned) x;
}

void require_file(const std::string& path, const std::string& what) {
  std::ifstream in(path.c_str());
  if (!in.is_open()) usage_error("cannot read the " + what + " file '" + path + "'");
}

std::string literal_text(const relational::Literal* lit) {
  std::ostringstream out;
  out << (const char*) lit->s->name << "(";
  for (unsigned i = 0; i < lit->args.N; ++i) out << (i ? "," : "") << lit->args(i);
  out << ")";
  return out.str();
}

std::string plan_text(const relational::LitL& plan) {
  std::string out;
  for (unsigned i = 0; i < plan.N; ++i) {
    if (i) out += " ";
    out += literal_text(plan(i));
  }
  return out;
}

// libPRADA's Reward::read takes types 0 (a literal) and 1 (a list) and stops on type 2
// (maximize a function: "not implemented yet"); the harness reads type 2 itself, as its
// writer writes it (the type, comment lines, the function atom), and builds the reward as
// libPRADA's own demo with a function does (MaximizeReward of "f(args)=1", offset 0).
relational::Reward* read_reward(const std::string& path) {
  std::ifstream in(path.c_str());
  std::string line;
  int type = -1;
  std::string function;
  while (std::getline(in, line)) {
    std::string::size_type start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    line = line.substr(start, line.find_last_not_of(" \t\r") + 1 - start);
    if (type < 0) {
      type = std::atoi(line.c_str());
      if (type != 2) break;
    } else {
      function = line;
      break;
    }
  }
  if (type != 2) return relational::Reward::read(path.c_str());
  if (function.empty()) usage_error("the reward file '" + path + "' of type 2 names no function");
  if (function.find('=') == std::string::npos) function += "=1";
  relational::MaximizeReward* reward =
      new relational::MaximizeReward(relational::Literal::get(function.c_str()));
  reward->offset = 0;
  return reward;
}

void print_value(const char* key, double value) {
  if (std::isfinite(value)) std::printf("\t%s=%.10g", key, value);
  else std::printf("\t%s=nan", key);
}

int plan_main(const Options& o) {
  const std::string symbols_file = text(o, "symbols", NULL), rules_file = text(o, "rules", NULL);
  const std::string state_file = text(o, "state", NULL), reward_file = text(o, "reward", NULL);
  require_file(symbols_file, "symbols");
  require_file(rules_file, "rules");
  require_file(state_file, "state");
  require_file(reward_file, "reward");
  const std::string planner_name = text(o, "planner", "prada");
  // libPRADA's plan demo (test/relational_plan/config): PRADA horizon 4, 500 samples, noise
  // softener 0.2; UCT horizon 4, 2000 episodes, c = 1; SST horizon 2, branching 3; discount
  // 0.95; noise scaling 0.75 for UCT and SST.
  const bool is_prada = planner_name == "prada" || planner_name == "aprada";
  if (!is_prada && planner_name != "uct" && planner_name != "sst")
    usage_error("--planner is prada, aprada, uct or sst, not '" + planner_name + "'");
  const unsigned horizon = count(o, "horizon", planner_name == "sst" ? "2" : "4");
  const unsigned samples = count(o, "samples", "500");
  const double softener = number(o, "softener", "0.2");
  const double discount = number(o, "discount", "0.95");
  const unsigned episodes = count(o, "episodes", "2000");
  const double uct_c = number(o, "uct-c", "1");
  const unsigned branch = count(o, "branch", "3");
  const double noise_scaling = number(o, "noise-scaling", "0.75");
  const unsigned seed = count(o, "seed", "1234");
  const unsigned calls = count(o, "calls", "1");
  const bool do_nothing = count(o, "do-nothing", "1") != 0;

  double t0 = now();
  relational::SymL symbols;
  relational::ArgumentTypeL types;
  relational::readSymbolsAndTypes(symbols, types, (const char*) symbols_file.c_str());
  relational::SymbolicState s;
  std::ifstream in_state(state_file.c_str());
  s.read(in_state);
  relational::reason::setConstants(s.state_constants);
  relational::Reward* reward = read_reward(reward_file);
  relational::RuleSet rules;
  relational::RuleSet::read(rules_file.c_str(), rules);
  if (do_nothing) rules.append(relational::Rule::getDoNothingRule());  // as the demo does
  relational::RuleSet ground_rules;
  relational::RuleSet::ground_with_filtering(ground_rules, rules,
                                             relational::reason::getConstants(), s);
  relational::NID_Planner* planner = NULL;
  if (planner_name == "sst") {
    planner = new relational::NID_SST(branch);
    planner->setNoiseScalingFactor(noise_scaling);
  } else if (planner_name == "uct") {
    relational::NID_UCT* uct = new relational::NID_UCT();
    uct->setNumEpisodes(episodes);
    uct->setC(uct_c);
    uct->setNoiseScalingFactor(noise_scaling);
    planner = uct;
  } else {
    relational::PRADA_Planner* prada = planner_name == "aprada" ? new relational::A_PRADA()
                                                                : new relational::PRADA_Planner();
    prada->setNumberOfSamples(samples);
    prada->setNoiseSoftener(softener);
    planner = prada;
  }
  planner->setDiscount(discount);
  planner->setHorizon(horizon);
  planner->setGroundRules(ground_rules);
  planner->setReward(reward);
  if (is_prada) ((relational::PRADA_Planner*) planner)->setStartState(s);  // builds the network
  std::printf("\n@peer\tsetup\tplanner=%s\tseconds=%.6f\tobjects=%u\tground_rules=%u"
              "\tground_actions=%u\n", planner_name.c_str(), now() - t0,
              relational::reason::getConstants().N, ground_rules.num(),
              planner->ground_actions.N);
  std::fflush(stdout);

  for (unsigned call = 0; call < calls; ++call) {
    rnd.seed(seed + call);
    relational::LitL plan;
    double value = NAN;
    double t1 = now();
    if (is_prada) {
      ((relational::PRADA_Planner*) planner)->plan_full(plan, value, s);
    } else {
      relational::Literal* action = planner->plan_action(s);
      if (action != NULL) plan.append(action);
    }
    double seconds = now() - t1;
    std::printf("\n@peer\tplan\tplanner=%s\tcall=%u\tseed=%u\tseconds=%.6f", planner_name.c_str(),
                call, seed + call, seconds);
    // libPRADA reports -100000 when no sampled plan beats doing nothing: no plan, no value
    print_value("value", plan.N > 0 ? value : NAN);
    std::printf("\tplan=%s\n", plan_text(plan).c_str());
    std::fflush(stdout);
  }
  return 0;
}

int learn_main(const Options& o) {
  const std::string symbols_file = text(o, "symbols", NULL), data_file = text(o, "data", NULL);
  const std::string out_file = text(o, "out", NULL), form = text(o, "form", "sasas");
  require_file(symbols_file, "symbols");
  require_file(data_file, "data");
  if (form != "sasas" && form != "sas_sas")
    usage_error("--form is sasas or sas_sas, not '" + form + "'");
  // libPRADA's learn demo (test/relational_learn/main.cpp): penalty 0.5, p_min 1e-10 and
  // 1e-11 for the noisy default rule, random seed 12345.
  const double alpha = number(o, "alpha", "0.5");
  const double p_min = number(o, "pmin", "1e-10");
  const double p_min_default = number(o, "pmin-default", "1e-11");
  const unsigned seed = count(o, "seed", "12345");

  rnd.seed(seed);
  relational::SymL symbols;
  relational::ArgumentTypeL types;
  relational::readSymbolsAndTypes(symbols, types, symbols_file.c_str());
  relational::StateTransitionL transitions =
      form == "sasas" ? relational::StateTransition::read_SASAS(data_file.c_str())
                      : relational::StateTransition::read_SAS_SAS(data_file.c_str());
  relational::learn::set_penalty(alpha);
  relational::learn::set_p_min(p_min, p_min_default);
  relational::RuleSetContainer rulesC;
  double t0 = now();
  relational::learn::learn_rules(rulesC, transitions, false, "learn.log", "verbose_learn.log", 0);
  double seconds = now() - t0;
  relational::write(rulesC.rules, out_file.c_str());
  std::printf("\n@peer\tlearn\tseconds=%.6f\ttransitions=%u\trules=%u\tout=%s\n", seconds,
              transitions.N, rulesC.rules.num(), out_file.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usage_error("usage: libprada_harness plan|learn --option value ...");
  std::string mode(argv[1]);
  if (mode == "plan") {
    static const char* const known[] = {"symbols", "rules", "state", "reward", "planner",
                                        "horizon", "samples", "softener", "discount",
                                        "episodes", "uct-c", "branch", "noise-scaling", "seed",
                                        "calls", "do-nothing", NULL};
    return plan_main(parse_options(argc, argv, 2, known));
  }
  if (mode == "learn") {
    static const char* const known[] = {"symbols", "data", "out", "form", "alpha", "pmin",
                                        "pmin-default", "seed", NULL};
    return learn_main(parse_options(argc, argv, 2, known));
  }
  usage_error("the first argument is plan or learn, not '" + mode + "'");
  return 2;
}
