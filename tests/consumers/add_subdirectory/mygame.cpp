// The game layer on the rope: cast the lure at a ledge, walk under it, print where the line bends.
#include <cstdio>
#include <string>
#include <utility>

#include <umirope/umirope.hpp>
#include <umirope_game/game.hpp>
using namespace umirope;

int fail(const std::string& message) {
    std::fprintf(stderr, "%s\n", message.c_str());
    return 1;
}

int main() {
    auto level = game::parseAsciiLevel("################\n"
                                       "#..............#\n"
                                       "#..............#\n"
                                       "#......####....#\n" // a ledge, x 56 to 88 px (8 px tiles)
                                       "#......####....#\n"
                                       "#..............#\n"
                                       "#..............#\n"
                                       "#..............#\n"
                                       "#.S..........G.#\n" // S the player's start, G the door
                                       "################\n",
                                       "mygame");
    if (!level) return fail(level.error().message);
    auto made = game::Game::create(std::move(level).value());
    if (!made) return fail(made.error().message);
    game::Game play = std::move(made).value();
    const game::Input right{game::kRight}, cast{game::kCast}, none{};
    play.step(right);                                          // face right
    play.step(none);
    play.step(cast);                                           // a neutral cast goes up and ahead
    for (int frame = 0; frame < 40; ++frame) play.step(none);  // the lure flies and hooks the ledge
    for (int frame = 0; frame < 60; ++frame) play.step(right); // walk under it: the line wraps
    if (play.lure().state != game::LureState::Hooked || !play.rope()) return fail("the lure did not hook");
    std::printf("hooked at (%g, %g), player at (%g, %g)\n", play.lure().position.x, play.lure().position.y,
                play.player().position.x, play.player().position.y);
    for (const Bend<float>& bend : play.rope()->bends()) std::printf("bend (%g, %g)\n", bend.point.x, bend.point.y);
    return 0;
}
